// stabgeom region --plane ai,aj --coeffs c0,...,cn | --section "p0;p1;p2"
//                 [--gamma hurwitz|shift:SIGMA|sector:MU|disc:C,R] [--json] [--svg FILE] [--png FILE] [--grid N] [--seed S]
#include <nlohmann/json.hpp>

#include <cstdio>
#include <fstream>
#include <ostream>
#include <sstream>

#include "proofs/recheck.hpp"
#include "cli/commands.hpp"
#include "reports/output.hpp"
#include "cli/section_options.hpp"
#include "geom/error.hpp"
#include "geom/region_summary.hpp"
#include "reports/svg.hpp"

namespace stabgeom::cli {
namespace {

struct RegionOptions : SectionOptions {
  std::string svg, png;
  bool json = false;
  int grid = 64;
  std::uint64_t seed = 1;
};

nlohmann::ordered_json point_json(const geom::PointQ& p) { return {to_string(p.first), to_string(p.second)}; }

nlohmann::ordered_json coefficients_json(const geom::Polynomial& p) {
  auto a = nlohmann::ordered_json::array();
  for (const Q& c : p.coefficients()) a.push_back(to_string(c));
  return a;
}

// The command that re-checks a point's stability on its own, or why none is needed.
std::string hurwitz_command(const geom::Section& s, const geom::PointQ& p) {
  const geom::Polynomial q = s.at(p.first, p.second);
  if (q.degree() != s.degree())
    return "none needed: the degree drops to " + std::to_string(q.degree()) + " < " + std::to_string(s.degree()) +
           " (the coefficient of s^" + std::to_string(s.degree()) + " vanishes)";
  return proofs::recheck::hurwitz(q.coefficients(), s.gamma.spec());
}

int run_region(const RegionOptions& o, std::ostream& out) {
  if (o.grid < 4 || o.grid > 1024) fail("bad-usage", "--grid", std::to_string(o.grid), "out of range", "4 <= N <= 1024");
  const geom::Section s = section_from(o, "region");
  geom::SummaryOptions so;
  so.grid = o.grid;
  so.seed = o.seed;
  const geom::RegionSummary r = geom::summarise_region(s, so);
  const auto& t = r.topology;
  // With a Γ other than the imaginary axis, the Hurwitz region is drawn beside it.
  const bool picture = !o.svg.empty() || !o.png.empty();
  const auto outline = picture ? reports::hurwitz_outline(s) : std::nullopt;
  const std::string svg = picture ? reports::region_svg(s, r, {}, "plot", {}, outline ? &*outline : nullptr) : "";

  nlohmann::ordered_json j;
  j["section"] = {{"p0", coefficients_json(s.p0)}, {"p1", coefficients_json(s.p1)}, {"p2", coefficients_json(s.p2)},
                  {"k1", s.k1_name}, {"k2", s.k2_name}, {"degree", s.degree()}};
  j["gamma"] = s.gamma.spec();
  j["gamma_region"] = s.gamma.region_text();
  j["empty"] = t.empty;
  j["components"] = t.components;
  j["unbounded"] = t.unbounded;
  const geom::ConvexityVerdict& cv = r.convexity;
  if (const auto convex = decided(cv.convex)) j["convex"] = *convex;
  else if (r.nonconvexity) j["convex"] = false;
  else j["convex"] = nullptr;
  nlohmann::ordered_json conv;
  // exact: decided from the boundary structure; certificate: only the sampled search's
  // certificate decides; sampled: nothing decided, no violation found.
  conv["strength"] = is_decided(cv.convex) ? "exact" : r.nonconvexity ? "certificate" : "sampled";
  conv["reason"] = cv.reason;
  if (cv.where) conv["where"] = {cv.where->first, cv.where->second};
  conv["arcs"] = cv.arcs;
  conv["corners"] = cv.corners;
  conv["undecided_corners"] = cv.undecided_corners;
  conv["segments_checked"] = r.segments_checked;
  conv["seed"] = o.seed;
  if (r.nonconvexity) {
    const auto& n = *r.nonconvexity;
    conv["certificate"] = {{"stable_p", point_json(n.p)}, {"stable_q", point_json(n.q)}, {"t", to_string(n.t)},
                           {"unstable_between", point_json(n.between)},
                           {"recheck_stable_p", hurwitz_command(s, n.p)},
                           {"recheck_stable_q", hurwitz_command(s, n.q)},
                           {"recheck_unstable", hurwitz_command(s, n.between)}};
  } else if (cv.convex == Truth::no) {
    conv["note"] = "not convex (exact); no rational certificate was constructed";
  } else if (!is_decided(cv.convex)) {
    conv["note"] = "not decided exactly; no violation found by sampling (not a proof)";
  }
  j["convexity"] = conv;
  nlohmann::ordered_json cert;
  if (t.never_stable) {
    cert = {{"kind", "never-stable"}, {"reason", *t.never_stable}};
  } else if (t.empty) {
    cert = {{"kind", "no-stable-face"}, {"faces", t.faces}, {"samples", t.samples}};
  } else {
    auto pts = nlohmann::ordered_json::array();
    for (std::size_t k = 0; k < t.component_witnesses.size(); ++k)
      pts.push_back({{"point", point_json(t.component_witnesses[k])},
                     {"unbounded", static_cast<bool>(t.component_unbounded[k])},
                     {"recheck", hurwitz_command(s, t.component_witnesses[k])}});
    cert = {{"kind", "stable-witnesses"}, {"components", pts}};
  }
  j["certificate"] = cert;
  auto extreme_json = [](const geom::ExtremeValue& e) {
    return nlohmann::ordered_json{{"value", e.value},
                                  {"interval", {to_string(e.lo), to_string(e.hi)}},
                                  {"at", {e.at_k1, e.at_k2}}};
  };
  if (r.exact_box) {
    const auto& b = *r.exact_box;
    j["bbox"] = {{"k1", {to_string(b.k1_inf.lo), to_string(b.k1_sup.hi)}},
                 {"k2", {to_string(b.k2_inf.lo), to_string(b.k2_sup.hi)}},
                 {"strength", "exact"},
                 {"note", "an outer enclosure: each end within 2^-40 relative of the exact extreme"}};
    j["inf"] = {{"k1", extreme_json(b.k1_inf)}, {"k2", extreme_json(b.k2_inf)}};
    j["sup"] = {{"k1", extreme_json(b.k1_sup)}, {"k2", extreme_json(b.k2_sup)}};
  } else if (r.bbox && !t.unbounded) {
    j["bbox"] = {{"k1", {to_string(r.bbox->k1_lo), to_string(r.bbox->k1_hi)}},
                 {"k2", {to_string(r.bbox->k2_lo), to_string(r.bbox->k2_hi)}},
                 {"strength", "sampled"},
                 {"grid", r.grid}};
  } else {
    j["bbox"] = nullptr;
  }
  auto polys = nlohmann::ordered_json::array();
  double total_area = 0;
  bool area_known = !t.empty && !t.unbounded;
  for (const auto& p : r.polygons) {
    if (!p) {
      polys.push_back(nullptr);
      area_known = false;
      continue;
    }
    std::size_t n = 0;
    for (const auto& loop : p->loops) n += loop.size();
    polys.push_back({{"vertices", n},
                     {"loops", p->loops.size()},
                     {"area", p->area ? nlohmann::ordered_json(to_string(*p->area)) : nlohmann::ordered_json(nullptr)},
                     {"area_approx", p->area_approx},
                     {"vertices_on_boundary", p->on_boundary}});
    total_area += p->area_approx;
  }
  j["polygons"] = polys;
  if (area_known) j["area"] = total_area;
  else if (t.empty) j["area"] = 0.0;
  else j["area"] = nullptr;
  j["view"] = {{"k1", {to_string(r.view.k1_lo), to_string(r.view.k1_hi)}},
               {"k2", {to_string(r.view.k2_lo), to_string(r.view.k2_hi)}}};
  j["arrangement"] = {{"curves", t.curves}, {"vertices", t.vertices}, {"edges", t.edges}, {"faces", t.faces},
                      {"samples", t.samples}, {"strength", "exact"}};

  if (!o.svg.empty()) reports::write_file_atomically(o.svg, svg, "--svg");
  if (!o.png.empty()) reports::write_png(o.png, svg, "--png");
  if (o.json) {
    out << j.dump(2) << '\n';
    return 0;
  }
  out << s.k1_name << ", " << s.k2_name << " section of degree " << s.degree();
  if (!s.gamma.is_hurwitz()) out << ", roots in " << s.gamma.region_text() << " (" << s.gamma.spec() << ")";
  out << '\n';
  if (t.never_stable) out << "empty: " << *t.never_stable << '\n';
  else if (t.empty) out << "empty: no stable face among " << t.faces << " faces (exact)\n";
  else
    out << t.components << " component(s), " << (t.unbounded ? "unbounded" : "bounded") << " (exact)\n";
  if (r.exact_box)
    out << "  " << s.k1_name << " in [" << r.exact_box->k1_inf.value << ", " << r.exact_box->k1_sup.value << "], "
        << s.k2_name << " in [" << r.exact_box->k2_inf.value << ", " << r.exact_box->k2_sup.value
        << "] (exact extremes, rounded)\n";
  for (const auto& w : t.component_witnesses)
    out << "  stable witness (" << to_string(w.first) << ", " << to_string(w.second) << "): " << hurwitz_command(s, w) << '\n';
  if (certainly(cv.convex) && !t.empty) out << "convex (exact): " << cv.reason << '\n';
  if (cv.convex == Truth::no) out << "not convex (exact): " << cv.reason << '\n';
  if (r.nonconvexity)
    out << "  certificate: (" << to_string(r.nonconvexity->between.first) << ", "
        << to_string(r.nonconvexity->between.second) << ") is unstable between two stable points\n";
  if (!is_decided(cv.convex) && !r.nonconvexity)
    out << "convexity: not decided exactly (" << cv.reason << "); no violation in " << r.segments_checked
        << " sampled segments (not a proof)\n";
  if (area_known) out << "  area " << total_area << " (polygon with exact vertices on the boundary)\n";
  return 0;
}

}  // namespace

void add_region_command(CLI::App& app, Action& action) {
  auto o = std::make_shared<RegionOptions>();
  CLI::App* sub = app.add_subcommand("region", "The stability region in a plane of two coefficients or a 2-D section");
  add_section_options(*sub, *o);
  sub->add_flag("--json", o->json, "Print JSON: empty, components, convex, certificate, bbox, unbounded, ...");
  sub->add_option("--svg", o->svg, "Write an SVG plot of the region to FILE");
  sub->add_option("--png", o->png, "Write the plot as PNG to FILE (rendered by rsvg-convert, Debian's librsvg2-bin)");
  sub->add_option("--grid", o->grid, "Exact grid resolution of the sampled picture, bbox and convexity pool")->capture_default_str();
  sub->add_option("--seed", o->seed, "Seed of the convexity search")->check(seed_validator())->capture_default_str();
  sub->callback([o, &action] { action = [o](std::ostream& out) { return run_region(*o, out); }; });
}

}  // namespace stabgeom::cli
