// stabgeom curve --plane ai,aj --coeffs c0,...,cn | --section "p0;p1;p2" [--json]
#include <nlohmann/json.hpp>

#include <ostream>

#include "cli/commands.hpp"
#include "cli/section_options.hpp"
#include "geom/curve.hpp"
#include "geom/error.hpp"

namespace stabgeom::cli {
namespace {

struct CurveOptions : SectionOptions {
  bool json = false;
};

nlohmann::ordered_json algebraic_json(const geom::AlgebraicNumber& a) {
  auto poly = nlohmann::ordered_json::array();
  for (const Q& c : a.poly.coefficients()) poly.push_back(to_string(c));
  return {{"value", a.approx()}, {"interval", {to_string(a.lo), to_string(a.hi)}}, {"polynomial", poly}};
}

nlohmann::ordered_json points_json(const std::vector<geom::SpecialPoint>& ps) {
  auto out = nlohmann::ordered_json::array();
  for (const auto& p : ps) out.push_back({{"x", algebraic_json(p.t)}, {"point", {p.x, p.y}}});
  return out;
}

int run_curve(const CurveOptions& o, std::ostream& out) {
  const geom::Section s = section_from(o, "curve");
  const geom::DDecomposition dd = geom::decompose(s);
  if (!dd.has_curve())
    fail("no-curve", "curve", "", "this section has no D-curve: its boundary is made of lines only",
         "a section whose crossing system is not singular at every frequency");
  const geom::ParametricCurve c = geom::as_parametric(dd);
  const geom::CurveAnalysis a = geom::analyse_curve(c);
  const geom::SelfIntersections si = geom::find_self_intersections(c);

  nlohmann::ordered_json j;
  auto poly = [](const geom::Polynomial& p) { return geom::to_string(p, "x"); };
  j["curve"] = {{"parameter", "x = omega^2 > 0"},
                {s.k1_name, "(" + poly(c.nx) + ") / (" + poly(c.d) + ")"},
                {s.k2_name, "(" + poly(c.ny) + ") / (" + poly(c.d) + ")"}};
  auto inter = nlohmann::ordered_json::array();
  for (const auto& p : si.points)
    inter.push_back({{"t1", p.t1}, {"t2", p.t2}, {"point", {p.x, p.y}}, {"t1_plus_t2", algebraic_json(p.sum)},
                     {"t1_times_t2", p.product}, {"tangential", p.tangential}});
  j["self_intersections"] = inter;
  j["overlap"] = si.overlap;
  j["cusps"] = points_json(a.singular);
  j["inflections"] = points_json(a.inflections);
  j["vertical_tangents"] = points_json(a.vertical_tangents);
  j["horizontal_tangents"] = points_json(a.horizontal_tangents);
  j["poles"] = points_json(a.poles);
  j["arc_curvature_signs"] = a.arc_curvature_sign;
  j["strength"] = "exact: parameters are isolated algebraic numbers; points and t1, t2 are rounded";
  if (o.json) {
    out << j.dump(2) << '\n';
    return 0;
  }
  out << "D-curve of the " << s.k1_name << ", " << s.k2_name << " section, x = omega^2 > 0\n";
  out << "  " << s.k1_name << " = " << j["curve"][s.k1_name].get<std::string>() << "\n  " << s.k2_name << " = "
      << j["curve"][s.k2_name].get<std::string>() << '\n';
  if (si.overlap) out << "the curve retraces itself (infinitely many double points)\n";
  out << si.points.size() << " self-intersection(s)";
  for (const auto& p : si.points)
    out << "\n  x1 = " << p.t1 << ", x2 = " << p.t2 << " at (" << p.x << ", " << p.y << ")"
        << (p.tangential ? " tangential" : "");
  out << '\n' << a.singular.size() << " cusp(s), " << a.inflections.size() << " inflection(s), "
      << a.poles.size() << " pole(s) (exact)\n";
  return 0;
}

}  // namespace

void add_curve_command(CLI::App& app, Action& action) {
  auto o = std::make_shared<CurveOptions>();
  CLI::App* sub = app.add_subcommand("curve", "Exact analysis of the D-curve: self-intersections, cusps, inflections");
  add_section_options(*sub, *o);
  sub->add_flag("--json", o->json, "Print JSON: self_intersections, overlap, cusps, inflections, ...");
  sub->callback([o, &action] { action = [o](std::ostream& out) { return run_curve(*o, out); }; });
}

}  // namespace stabgeom::cli
