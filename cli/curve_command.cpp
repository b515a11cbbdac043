// stabgeom curve --plane ai,aj --coeffs c0,...,cn | --section "p0;p1;p2" |
//                --parametric "X;Y[;D]" --range lo,hi   [--json]
#include <nlohmann/json.hpp>

#include <functional>
#include <optional>
#include <ostream>

#include "cli/commands.hpp"
#include "cli/hard_limit.hpp"
#include "cli/section_options.hpp"
#include "geom/curve.hpp"
#include "geom/error.hpp"
#include "geom/region.hpp"
#include "geom/region_geometry.hpp"

namespace stabgeom::cli {
namespace {

struct CurveOptions : SectionOptions {
  std::string parametric, range;
  bool json = false;
};

nlohmann::ordered_json algebraic_json(const geom::AlgebraicNumber& a) {
  auto poly = nlohmann::ordered_json::array();
  for (const Q& c : a.poly.coefficients()) poly.push_back(to_string(c));
  return {{"value", a.approx()}, {"interval", {to_string(a.lo), to_string(a.hi)}}, {"polynomial", poly}};
}

// Where a curve parameter lies relative to the stability region (D-curves only).
using Locator = std::function<nlohmann::ordered_json(const geom::AlgebraicNumber&)>;

nlohmann::ordered_json points_json(const std::vector<geom::SpecialPoint>& ps, const std::string& var,
                                   const Locator& locate) {
  auto out = nlohmann::ordered_json::array();
  for (const auto& p : ps) out.push_back({{var, algebraic_json(p.t)}, {"parameter", algebraic_json(p.t)}, {"point", {p.x, p.y}},
                   {"location", locate(p.t)}});
  return out;
}

int run_curve(const CurveOptions& o, std::ostream& out) {
  const auto limit = time_limit(o);  // the exact work below, bounded by --seconds
  const HardLimit hard(o.seconds);    // also where the work polls nothing (inside CGAL)
  const bool parametric = !o.parametric.empty();
  if (parametric && (!o.plane.empty() || !o.section.empty()))
    fail("bad-usage", "curve", "", "--parametric takes no --plane or --section", "one of --plane, --section, --parametric");
  if (!parametric && !o.range.empty())
    fail("bad-usage", "--range", o.range, "--range goes with --parametric", "--parametric \"X;Y[;D]\" --range lo,hi");
  std::string k1 = "X", k2 = "Y", var = "t";
  geom::ParametricCurve c;
  std::optional<geom::BoundaryStructure> boundary;
  geom::Gamma gamma;  // the section's root region (for the parameter's meaning)
  if (parametric) {
    c = parametric_from(o.parametric, o.range);
  } else {
    const geom::Section s = section_from(o, "curve");
    const geom::ExactRegion region(s);
    const geom::DDecomposition& dd = region.decomposition();
    if (!dd.has_curve())
      fail("no-curve", "curve", "", "this section has no D-curve: its boundary is made of lines only",
           "a section whose crossing system is not singular at every frequency");
    c = geom::as_parametric(dd);
    boundary = region.boundary();
    k1 = s.k1_name, k2 = s.k2_name, var = "x";
    gamma = s.gamma;
  }
  const geom::CurveAnalysis a = geom::analyse_curve(c);
  // The D-curve's double points are part of its boundary structure: computed once.
  const geom::SelfIntersections si =
      boundary && boundary->self_intersections ? *boundary->self_intersections : geom::find_self_intersections(c);
  const Locator locate = [&](const geom::AlgebraicNumber& t) -> nlohmann::ordered_json {
    if (!boundary) return nullptr;
    return geom::locate_on_curve(*boundary, t);
  };

  nlohmann::ordered_json j;
  auto poly = [&](const geom::Polynomial& p) { return geom::to_string(p, var); };
  const std::string range = "(" + to_string(c.t_lo) + ", " + (c.t_hi ? to_string(*c.t_hi) : std::string("inf")) + ")";
  j["curve"] = {{"parameter", parametric ? "t in " + range : gamma.parameter_text()},
                {k1, "(" + poly(c.nx) + ") / (" + poly(c.d) + ")"},
                {k2, "(" + poly(c.ny) + ") / (" + poly(c.d) + ")"}};
  if (!parametric) j["gamma"] = gamma.spec();
  auto inter = nlohmann::ordered_json::array();
  std::vector<std::string> where;
  for (const auto& p : si.points) {
    nlohmann::ordered_json loc = nullptr;
    if (boundary) {
      // On the boundary when either branch through the point borders the region.
      const std::string l1 = geom::locate_on_curve(*boundary, {geom::Polynomial(), p.t1_lo, p.t1_hi});
      const std::string l2 = geom::locate_on_curve(*boundary, {geom::Polynomial(), p.t2_lo, p.t2_hi});
      loc = l1 == "boundary" || l2 == "boundary" ? "boundary" : l1 == "outside" && l2 == "outside" ? "outside" : "undecided";
      where.push_back(loc);
    }
    inter.push_back({{"t1", p.t1}, {"t2", p.t2}, {"point", {p.x, p.y}}, {"location", loc},
                     {"t1_plus_t2", algebraic_json(p.sum)}, {"t1_times_t2", p.product.approx()},
                     {"t1_times_t2_exact", algebraic_json(p.product)},
                     {"t1_enclosure", {to_string(p.t1_lo), to_string(p.t1_hi)}},
                     {"t2_enclosure", {to_string(p.t2_lo), to_string(p.t2_hi)}}, {"tangential", p.tangential}});
  }
  j["self_intersections"] = inter;
  j["overlap"] = si.overlap;
  j["cusps"] = points_json(a.singular, var, locate);
  j["inflections"] = points_json(a.inflections, var, locate);
  j["vertical_tangents"] = points_json(a.vertical_tangents, var, locate);
  j["horizontal_tangents"] = points_json(a.horizontal_tangents, var, locate);
  j["poles"] = points_json(a.poles, var, locate);
  j["arc_curvature_signs"] = a.arc_curvature_sign;
  j["strength"] = "exact: parameters are isolated algebraic numbers (t1 + t2 and t1 t2 exact, t1 and t2 "
                  "certified enclosures); locations exact; points are rounded";
  if (o.json) {
    out << j.dump(2) << '\n';
    return 0;
  }
  if (parametric) out << "the curve t -> (X, Y), t in " << range << '\n';
  else out << "D-curve of the " << k1 << ", " << k2 << " section, x = omega^2 > 0\n";
  out << "  " << k1 << " = " << j["curve"][k1].get<std::string>() << "\n  " << k2 << " = "
      << j["curve"][k2].get<std::string>() << '\n';
  if (si.overlap) out << "the curve retraces itself (infinitely many double points)\n";
  out << si.points.size() << " self-intersection(s)";
  for (std::size_t k = 0; k < si.points.size(); ++k) {
    const auto& p = si.points[k];
    out << "\n  " << var << "1 = " << p.t1 << ", " << var << "2 = " << p.t2 << " at (" << p.x << ", " << p.y << ")"
        << (p.tangential ? " tangential" : "") << (k < where.size() ? ", " + where[k] : "");
  }
  out << '\n' << a.singular.size() << " cusp(s), " << a.inflections.size() << " inflection(s), "
      << a.poles.size() << " pole(s) (exact)\n";
  return 0;
}

}  // namespace

void add_curve_command(CLI::App& app, Action& action) {
  auto o = std::make_shared<CurveOptions>();
  CLI::App* sub = app.add_subcommand("curve", "Exact analysis of the D-curve: self-intersections, cusps, inflections");
  add_section_options(*sub, *o);
  sub->add_option("--parametric", o->parametric, "\"X;Y[;D]\": the curve t -> (X, Y) / D, each c0,c1,... ascending in t");
  sub->add_option("--range", o->range, "lo,hi: the parameter range of --parametric (hi may be inf)");
  sub->add_flag("--json", o->json, "Print JSON: self_intersections, overlap, cusps, inflections, ...");
  sub->callback([o, &action] { action = [o](std::ostream& out) { return run_curve(*o, out); }; });
}

}  // namespace stabgeom::cli
