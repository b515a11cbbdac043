#include "reports/region_report.hpp"

#include <sstream>

#include "proofs/recheck.hpp"

namespace stabgeom::reports {
namespace {

using nlohmann::ordered_json;

ordered_json point_json(const geom::PointQ& p) { return {to_string(p.first), to_string(p.second)}; }

ordered_json coefficients_json(const geom::Polynomial& p) {
  auto a = ordered_json::array();
  for (const Q& c : p.coefficients()) a.push_back(to_string(c));
  return a;
}

// How convexity was decided, with the certificate of a violation and its re-checks.
ordered_json convexity_json(const geom::Section& s, const geom::RegionSummary& r, std::uint64_t seed) {
  const geom::ConvexityVerdict& cv = r.convexity;
  ordered_json conv;
  // exact: decided from the boundary structure; certificate: only the sampled search's
  // certificate decides; sampled: nothing decided, no violation found.
  conv["strength"] = is_decided(cv.convex) ? "exact" : r.nonconvexity ? "certificate" : "sampled";
  conv["reason"] = cv.reason;
  if (cv.where) conv["where"] = {cv.where->first, cv.where->second};
  conv["arcs"] = cv.arcs;
  conv["corners"] = cv.corners;
  conv["undecided_corners"] = cv.undecided_corners;
  conv["segments_checked"] = r.segments_checked;
  conv["seed"] = seed;
  if (r.nonconvexity) {
    const auto& n = *r.nonconvexity;
    conv["certificate"] = {{"stable_p", point_json(n.p)}, {"stable_q", point_json(n.q)}, {"t", to_string(n.t)},
                           {"unstable_between", point_json(n.between)},
                           {"recheck_stable_p", stability_recheck(s, n.p)},
                           {"recheck_stable_q", stability_recheck(s, n.q)},
                           {"recheck_unstable", stability_recheck(s, n.between)}};
  } else if (cv.convex == Truth::no) {
    conv["note"] = "not convex (exact); no rational certificate was constructed";
  } else if (!is_decided(cv.convex)) {
    conv["note"] = "not decided exactly; no violation found by sampling (not a proof)";
  }
  return conv;
}

// Why the region is empty, or a stable witness in each component.
ordered_json certificate_json(const geom::Section& s, const geom::RegionTopology& t) {
  if (t.never_stable) return {{"kind", "never-stable"}, {"reason", *t.never_stable}};
  if (t.empty) return {{"kind", "no-stable-face"}, {"faces", t.faces}, {"samples", t.samples}};
  auto pts = ordered_json::array();
  for (std::size_t k = 0; k < t.component_witnesses.size(); ++k)
    pts.push_back({{"point", point_json(t.component_witnesses[k])},
                   {"unbounded", static_cast<bool>(t.component_unbounded[k])},
                   {"recheck", stability_recheck(s, t.component_witnesses[k])}});
  return {{"kind", "stable-witnesses"}, {"components", pts}};
}

// The bounding box (exact where the region is bounded), and the exact extremes.
void box_json(const geom::RegionSummary& r, ordered_json& j) {
  auto extreme_json = [](const geom::ExtremeValue& e) {
    return ordered_json{{"value", e.value}, {"interval", {to_string(e.lo), to_string(e.hi)}}, {"at", {e.at_k1, e.at_k2}}};
  };
  if (r.exact_box) {
    const auto& b = *r.exact_box;
    j["bbox"] = {{"k1", {to_string(b.k1_inf.lo), to_string(b.k1_sup.hi)}},
                 {"k2", {to_string(b.k2_inf.lo), to_string(b.k2_sup.hi)}},
                 {"strength", "exact"},
                 {"note", "an outer enclosure: each end within 2^-40 relative of the exact extreme"}};
    j["inf"] = {{"k1", extreme_json(b.k1_inf)}, {"k2", extreme_json(b.k2_inf)}};
    j["sup"] = {{"k1", extreme_json(b.k1_sup)}, {"k2", extreme_json(b.k2_sup)}};
  } else if (r.bbox && !r.topology.unbounded) {
    j["bbox"] = {{"k1", {to_string(r.bbox->k1_lo), to_string(r.bbox->k1_hi)}},
                 {"k2", {to_string(r.bbox->k2_lo), to_string(r.bbox->k2_hi)}},
                 {"strength", "sampled"},
                 {"grid", r.grid}};
  } else {
    j["bbox"] = nullptr;
  }
}

// The area of a bounded region from its polygons: known when every component has one.
std::optional<double> area_of(const geom::RegionSummary& r) {
  if (r.topology.empty || r.topology.unbounded) return std::nullopt;
  double total = 0;
  for (const auto& p : r.polygons) {
    if (!p) return std::nullopt;
    total += p->area_approx;
  }
  return total;
}

}  // namespace

std::string stability_recheck(const geom::Section& s, const geom::PointQ& p) {
  const geom::Polynomial q = s.at(p.first, p.second);
  if (q.degree() != s.degree())
    return "none needed: the degree drops to " + std::to_string(q.degree()) + " < " + std::to_string(s.degree()) +
           " (the coefficient of s^" + std::to_string(s.degree()) + " vanishes)";
  return proofs::recheck::hurwitz(q.coefficients(), s.gamma.spec());
}

ordered_json region_json(const geom::Section& s, const geom::RegionSummary& r, std::uint64_t seed, bool boundary_points) {
  const auto& t = r.topology;
  ordered_json j;
  j["section"] = {{"p0", coefficients_json(s.p0)}, {"p1", coefficients_json(s.p1)}, {"p2", coefficients_json(s.p2)},
                  {"k1", s.k1_name}, {"k2", s.k2_name}, {"degree", s.degree()}};
  j["gamma"] = s.gamma.spec();
  j["gamma_region"] = s.gamma.region_text();
  j["empty"] = t.empty;
  j["components"] = t.components;
  j["unbounded"] = t.unbounded;
  j["bounded"] = !t.unbounded;  // the empty set too: region_bounded of the claim language
  if (const auto convex = decided(r.convexity.convex)) j["convex"] = *convex;
  else if (r.nonconvexity) j["convex"] = false;
  else j["convex"] = nullptr;
  j["convexity"] = convexity_json(s, r, seed);
  j["certificate"] = certificate_json(s, t);
  box_json(r, j);
  auto polys = ordered_json::array();
  for (const auto& p : r.polygons) {
    if (!p) {
      polys.push_back(nullptr);
      continue;
    }
    std::size_t n = 0;
    for (const auto& loop : p->loops) n += loop.size();
    polys.push_back({{"vertices", n},
                     {"loops", p->loops.size()},
                     {"area", p->area ? ordered_json(to_string(*p->area)) : ordered_json(nullptr)},
                     {"area_approx", p->area_approx},
                     {"vertices_on_boundary", p->on_boundary}});
    if (boundary_points) {
      // The loops' vertices as doubles, for plotting (the exact ones are rationals with
      // long denominators; their exactness is in vertices_on_boundary).
      auto loops = ordered_json::array();
      for (const auto& loop : p->loops) {
        auto points = ordered_json::array();
        for (const auto& [x, y] : loop) points.push_back({to_double(x), to_double(y)});
        loops.push_back(points);
      }
      polys.back()["boundary_approx"] = loops;
    }
  }
  j["polygons"] = polys;
  if (const auto area = area_of(r)) j["area"] = *area;
  else if (t.empty) j["area"] = 0.0;
  else j["area"] = nullptr;
  j["view"] = {{"k1", {to_string(r.view.k1_lo), to_string(r.view.k1_hi)}},
               {"k2", {to_string(r.view.k2_lo), to_string(r.view.k2_hi)}}};
  j["arrangement"] = {{"curves", t.curves}, {"vertices", t.vertices}, {"edges", t.edges}, {"faces", t.faces},
                      {"samples", t.samples}, {"strength", "exact"}};
  return j;
}

std::string region_text(const geom::Section& s, const geom::RegionSummary& r) {
  const auto& t = r.topology;
  const geom::ConvexityVerdict& cv = r.convexity;
  std::ostringstream out;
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
    out << "  stable witness (" << to_string(w.first) << ", " << to_string(w.second) << "): " << stability_recheck(s, w) << '\n';
  if (certainly(cv.convex) && !t.empty) out << "convex (exact): " << cv.reason << '\n';
  if (cv.convex == Truth::no) out << "not convex (exact): " << cv.reason << '\n';
  if (r.nonconvexity)
    out << "  certificate: (" << to_string(r.nonconvexity->between.first) << ", "
        << to_string(r.nonconvexity->between.second) << ") is unstable between two stable points\n";
  if (!is_decided(cv.convex) && !r.nonconvexity)
    out << "convexity: not decided exactly (" << cv.reason << "); no violation in " << r.segments_checked
        << " sampled segments (not a proof)\n";
  if (const auto area = area_of(r)) out << "  area " << *area << " (polygon with exact vertices on the boundary)\n";
  return out.str();
}

}  // namespace stabgeom::reports
