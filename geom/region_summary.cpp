#include "geom/region_summary.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

#include "geom/error.hpp"
#include "geom/stop.hpp"

namespace stabgeom::geom {
namespace {

// A rational close to v with a power-of-two denominator: short to print, exact to use.
Q round_to(double v, int bits) {
  const double scale = std::ldexp(1.0, bits);
  Q q(static_cast<long>(std::llround(v * scale)));
  q /= Z(1) << bits;
  return q;
}

// 2^(j/4) for j = 0 ... 3, rounded to rationals (a sampling grid, not a value that decides).
const Q kQuarterPowers[4] = {fraction(1, 1), fraction(1189207, 1000000), fraction(1414214, 1000000), fraction(1681793, 1000000)};

// A window around the region's finite features: the witnesses of its components, the
// curve's special points (axis crossings, tangencies) and its start, and where the curve
// bends nearest the origin. The special points include the ends of isolating intervals
// around poles, where the curve runs off to its asymptotes, and an unbounded component's
// witness may lie far out: a feature farther out than kFar times the bend's size (or,
// without a curve, the median feature's) is left out, so that an unbounded region is
// framed where it bends, not at its asymptotes (issue 41).
Box view_of(const RegionTopology& t, const DDecomposition& dd) {
  const auto size = [](const PointQ& p) { return std::max(std::fabs(to_double(p.first)), std::fabs(to_double(p.second))); };
  std::vector<PointQ> features = t.component_witnesses;
  if (dd.has_curve())
    for (const auto& c : critical_frequencies(dd, fraction(1, 1 << 10))) {
      for (const Q& x : {c.first, c.second})
        if (sgn(x) > 0)
          if (auto p = dd.curve_point(x)) features.push_back(*p);
    }
  if (auto p = dd.curve_point(fraction(1, 1 << 20))) features.push_back(*p);
  // The bend: of the curve at x = 2^(k/4), |k| <= 40, the point nearest the origin and its
  // two neighbours (a hyperbola's vertex, which is no special point).
  std::vector<PointQ> pts;
  if (dd.has_curve()) {
    std::vector<std::optional<PointQ>> along;
    for (int k = -40; k <= 40; ++k) {
      const int j = k >= 0 ? k : -k;
      Q x = Q(Z(1) << (j / 4)) * kQuarterPowers[j % 4];
      if (k < 0) x = 1 / x;
      along.push_back(dd.curve_point(x));
    }
    std::optional<std::size_t> nearest;
    for (std::size_t i = 0; i < along.size(); ++i)
      if (along[i] && std::isfinite(size(*along[i])) && (!nearest || size(*along[i]) < size(*along[*nearest]))) nearest = i;
    if (nearest)
      for (std::size_t i = *nearest ? *nearest - 1 : 0; i <= std::min(*nearest + 1, along.size() - 1); ++i)
        if (along[i]) pts.push_back(*along[i]);
  }
  std::vector<double> sizes;
  for (const auto& p : features)
    if (std::isfinite(size(p))) sizes.push_back(size(p));
  if (!sizes.empty() || !pts.empty()) {
    constexpr double kFar = 100;
    double reference = 0;
    if (!pts.empty()) {
      reference = size(pts.front());
      for (const auto& p : pts) reference = std::min(reference, size(p));
    } else {
      std::nth_element(sizes.begin(), sizes.begin() + static_cast<std::ptrdiff_t>(sizes.size() / 2), sizes.end());
      reference = sizes[sizes.size() / 2];
    }
    for (const auto& p : features)
      if (size(p) <= kFar * std::max(reference, 1.0)) pts.push_back(p);
  }
  if (pts.empty()) pts = features;
  if (pts.empty()) return {Q(-1), Q(1), Q(-1), Q(1)};
  double x0 = HUGE_VAL, x1 = -HUGE_VAL, y0 = HUGE_VAL, y1 = -HUGE_VAL;
  for (const auto& [a, b] : pts) {
    const double u = to_double(a), v = to_double(b);
    if (!std::isfinite(u) || !std::isfinite(v) || std::fabs(u) > 1e12 || std::fabs(v) > 1e12) continue;
    x0 = std::min(x0, u), x1 = std::max(x1, u), y0 = std::min(y0, v), y1 = std::max(y1, v);
  }
  if (!(x0 <= x1)) return {Q(-1), Q(1), Q(-1), Q(1)};
  double w = x1 - x0, h = y1 - y0;
  const double cx = (x0 + x1) / 2, cy = (y0 + y1) / 2;
  // An unbounded region is shown with room around its features (at least their distance
  // from the origin's order, so that features at one point do not make a pinhole), and a
  // wider margin: its boundary runs on past the window.
  const double floor = t.unbounded ? 0.5 * std::max({std::fabs(cx), std::fabs(cy), 1.0}) : 0;
  const double s = std::max({w, h, floor, 1e-9 * std::max(std::fabs(x0), std::fabs(y0)), 1e-12});
  w = std::max({w, 0.2 * s, floor});
  h = std::max({h, 0.2 * s, floor});
  const double margin = t.unbounded ? 1.0 : 0.65;
  const int bits = std::max(0, 20 - static_cast<int>(std::ceil(std::log2(std::max(w, h)))));
  return {round_to(cx - margin * w, bits), round_to(cx + margin * w, bits), round_to(cy - margin * h, bits),
          round_to(cy + margin * h, bits)};
}

std::optional<NonConvexity> check_segment(const StabilityProbe& s, const PointQ& p, const PointQ& q, int steps) {
  for (int i = 1; i < steps; ++i) {
    const Q t = fraction(i, steps);
    const PointQ m{p.first + t * (q.first - p.first), p.second + t * (q.second - p.second)};
    if (!s.is_stable_at(m.first, m.second)) return NonConvexity{p, q, m, t};
  }
  return std::nullopt;
}

// The window a grid x grid partition of which samples the region: cell centres, each
// decided exactly (the interval filter, then exact: the same answers as locating each
// point in the arrangement, tests/geom/region_test.cpp, at a fraction of the cost).
class Framing {
 public:
  Framing(RegionSummary& r, const StabilityProbe& probe, const SummaryOptions& o) : r_(r), probe_(probe), o_(o) {}

  // Frames r.view: around the exact box of a bounded region, or around the stable grid
  // points of one the grid finds, widened while it touches the border; holding the points
  // to show where they lie near. Fills the grid for the final view.
  void frame() {
    if (o_.window) {
      r_.view = *o_.window;
      fill();
      return;
    }
    if (!holds_shown(r_.view)) r_.view = around(with_shown(r_.view), 1.1);
    const RegionTopology& t = r_.topology;
    if (!t.empty && !t.unbounded && r_.exact_box) {
      // The exact extremes frame it best (thin spikes and cusps escape any grid), and they
      // are known before any grid: one fill, not the search below that they would overrule.
      const ExactBox& e = *r_.exact_box;
      const Box box{e.k1_inf.lo, e.k1_sup.hi, e.k2_inf.lo, e.k2_sup.hi};
      r_.view = around(with_shown(box), holds_shown(box) ? 1.15 : 1.25);
      fill();
      return;
    }
    fill();
    if (t.empty || t.unbounded) return;
    // Fit the view to the bounded region: zoom in on the witnesses when the grid missed
    // the region, widen while the region touches the border, then frame it.
    if (!stable_bbox()) {
      r_.view = around(near_witnesses(), 1);
      fill();
    }
    for (int round = 0; round < 40 && touches_border(); ++round) {
      r_.view = around(r_.view, 2);
      fill();
    }
    if (auto b = stable_bbox()) {
      r_.view = around(*b, 1.3);
      fill();
    }
  }

  std::optional<Box> stable_bbox() const {
    std::optional<Box> b;
    for (std::size_t k = 0; k < r_.grid_points.size(); ++k) {
      if (!r_.grid_stable[k]) continue;
      const auto& p = r_.grid_points[k];
      if (!b) b = Box{p.first, p.first, p.second, p.second};
      b->k1_lo = std::min(b->k1_lo, p.first), b->k1_hi = std::max(b->k1_hi, p.first);
      b->k2_lo = std::min(b->k2_lo, p.second), b->k2_hi = std::max(b->k2_hi, p.second);
    }
    return b;
  }

 private:
  void fill() {
    r_.grid = o_.grid;
    r_.grid_points.clear();
    const Q dx = (r_.view.k1_hi - r_.view.k1_lo) / o_.grid, dy = (r_.view.k2_hi - r_.view.k2_lo) / o_.grid;
    for (int j = 0; j < o_.grid; ++j)
      for (int i = 0; i < o_.grid; ++i)
        r_.grid_points.push_back({r_.view.k1_lo + dx * (2 * i + 1) / 2, r_.view.k2_lo + dy * (2 * j + 1) / 2});
    r_.grid_stable.clear();
    for (const auto& p : r_.grid_points) {
      poll_stop();
      r_.grid_stable.push_back(probe_.is_stable_at(p.first, p.second));
    }
  }

  bool touches_border() const {
    for (int j = 0; j < o_.grid; ++j)
      for (int i = 0; i < o_.grid; ++i)
        if ((i == 0 || j == 0 || i == o_.grid - 1 || j == o_.grid - 1) && r_.grid_stable[static_cast<std::size_t>(j * o_.grid + i)])
          return true;
    return false;
  }

  // A box of 1/16 of the witnesses' magnitude around them, to be widened.
  Box near_witnesses() const {
    const auto& w = r_.topology.component_witnesses;
    Box b{w[0].first, w[0].first, w[0].second, w[0].second};
    for (const auto& p : w)
      b = {std::min(b.k1_lo, p.first), std::max(b.k1_hi, p.first), std::min(b.k2_lo, p.second), std::max(b.k2_hi, p.second)};
    double m = 1;
    for (const auto& p : w) m = std::max({m, std::fabs(to_double(p.first)), std::fabs(to_double(p.second))});
    const Q half = round_to(m / 32, std::max(0, 20 - static_cast<int>(std::ceil(std::log2(m)))));
    return Box{b.k1_lo - half, b.k1_hi + half, b.k2_lo - half, b.k2_hi + half};
  }

  // The box scaled by `factor` about its centre (at least 0.3 of its larger side each way),
  // its corners rounded to short dyadic rationals.
  static Box around(const Box& b, double factor) {
    const double x0 = to_double(b.k1_lo), x1 = to_double(b.k1_hi), y0 = to_double(b.k2_lo), y1 = to_double(b.k2_hi);
    const double s = std::max({x1 - x0, y1 - y0, 1e-9});
    const double w = std::max(x1 - x0, 0.3 * s) * factor, h = std::max(y1 - y0, 0.3 * s) * factor;
    const double cx = (x0 + x1) / 2, cy = (y0 + y1) / 2;
    const int bits = std::max(0, 20 - static_cast<int>(std::ceil(std::log2(std::max(w, h)))));
    return Box{round_to(cx - w / 2, bits), round_to(cx + w / 2, bits), round_to(cy - h / 2, bits), round_to(cy + h / 2, bits)};
  }

  // The box grown to hold the points to show that lie outside it but near (within three
  // times its size); unchanged when there are none.
  Box with_shown(Box b) const {
    const double x0 = to_double(b.k1_lo), x1 = to_double(b.k1_hi), y0 = to_double(b.k2_lo), y1 = to_double(b.k2_hi);
    const double reach = 3 * std::max({x1 - x0, y1 - y0, 1e-9});
    for (const auto& p : o_.show) {
      const double u = to_double(p.first), v = to_double(p.second);
      if (!(u >= x0 - reach && u <= x1 + reach && v >= y0 - reach && v <= y1 + reach)) continue;
      b = {std::min(b.k1_lo, p.first), std::max(b.k1_hi, p.first), std::min(b.k2_lo, p.second), std::max(b.k2_hi, p.second)};
    }
    return b;
  }

  bool holds_shown(const Box& b) const {
    const Box g = with_shown(b);
    return g.k1_lo == b.k1_lo && g.k1_hi == b.k1_hi && g.k2_lo == b.k2_lo && g.k2_hi == b.k2_hi;
  }

  RegionSummary& r_;
  const StabilityProbe& probe_;
  const SummaryOptions& o_;
};

// The sampled non-convexity search: segments between components first (one of their
// points must be unstable), then seeded random pairs of stable points.
void search_nonconvexity(RegionSummary& r, const StabilityProbe& probe, const SummaryOptions& o) {
  std::vector<PointQ> stable = r.topology.component_witnesses;
  for (std::size_t k = 0; k < r.grid_points.size(); ++k)
    if (r.grid_stable[k]) stable.push_back(r.grid_points[k]);
  const auto& w = r.topology.component_witnesses;
  for (std::size_t i = 0; i + 1 < w.size() && !r.nonconvexity; ++i) {
    ++r.segments_checked;
    r.nonconvexity = check_segment(probe, w[i], w[i + 1], 256);
  }
  std::mt19937_64 rng(o.seed);
  for (int k = 0; k < o.segments && !r.nonconvexity && stable.size() >= 2; ++k) {
    std::uniform_int_distribution<std::size_t> pick(0, stable.size() - 1);
    const std::size_t a = pick(rng), b = pick(rng);
    if (a == b) continue;
    ++r.segments_checked;
    r.nonconvexity = check_segment(probe, stable[a], stable[b], 8);
  }
}

}  // namespace

RegionSummary summarise_region(const Section& section, const SummaryOptions& o) {
  RegionSummary r;
  const ExactRegion region(section);
  r.topology = region.topology();
  r.decomposition = region.decomposition();
  r.exact_box = region.exact_box();
  const DDecomposition& dd = r.decomposition;
  r.view = view_of(r.topology, dd);
  r.boundary = region.boundary();
  r.convexity = decide_convexity(section, dd, r.topology, r.boundary);
  if (r.topology.never_stable) return r;
  r.polygons = polygonal_region(dd, r.boundary, o.polygon);
  const StabilityProbe probe(section);
  Framing framing(r, probe, o);
  framing.frame();
  r.bbox = framing.stable_bbox();
  search_nonconvexity(r, probe, o);
  if (r.nonconvexity && certainly(r.convexity.convex))
    throw InternalError("summarise_region: a non-convexity certificate for a region decided convex");
  if (r.convexity.certificate) r.nonconvexity = r.convexity.certificate;
  return r;
}

}  // namespace stabgeom::geom
