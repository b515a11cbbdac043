// The exact self-intersections against CGAL's sweep of the exact sampled polyline.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "geom/curve.hpp"
#include "geom/polyline.hpp"
#include "tests/support/seed.hpp"

using stabgeom::fraction;
using stabgeom::Q;
using stabgeom::to_double;
using stabgeom::geom::PointQ;
using stabgeom::geom::Polynomial;
namespace geom = stabgeom::geom;

TEST_CASE("the polyline sweep finds the nodal cubic's double point", "[geom][curve][sweep]") {
  // (t^2 - 1, t^3 - t): the double point (0, 0) at t = -1 and t = 1.
  std::vector<PointQ> v;
  for (int k = 0; k <= 400; ++k) {
    const Q t = Q(-2) + fraction(k, 100);
    v.push_back({t * t - 1, t * t * t - t});
  }
  const auto crossings = geom::polyline_self_crossings(v);
  REQUIRE(crossings.size() == 1);
  CHECK(crossings[0] == PointQ{Q(0), Q(0)});  // t = -1 and t = 1 are vertices: exact
}

TEST_CASE("the polyline sweep reports a vertex lying inside another segment", "[geom][curve][sweep]") {
  // (0,0)-(2,0), then down and back up through (1,0), which is a vertex of the second part.
  const std::vector<PointQ> v{{Q(0), Q(0)}, {Q(2), Q(0)}, {Q(2), Q(-1)}, {Q(1), Q(-1)}, {Q(1), Q(0)}, {Q(1), Q(1)}};
  const auto crossings = geom::polyline_self_crossings(v);
  REQUIRE(crossings.size() == 1);
  CHECK(crossings[0] == PointQ{Q(1), Q(0)});
  // Consecutive segments alone meet at their shared vertex only: nothing to report.
  CHECK(geom::polyline_self_crossings({{Q(0), Q(0)}, {Q(1), Q(0)}, {Q(1), Q(1)}}).empty());
}

TEST_CASE("exact self-intersections agree with the sweep of the sampled polyline", "[geom][curve][sweep][random]") {
  // Random polynomial curves on (-2, 2). Every exact double point must have a polyline
  // crossing near it and every crossing an exact point near it, except where the
  // discrepancy is explained: a tangential contact (the polyline may cross 0 or 2 times),
  // a loop too small for the samples (|t2 - t1| within a few steps, e.g. near a cusp), a
  // branch ending within a few steps of the range's ends, or two double points closer
  // than the tolerance.
  std::mt19937_64 rng(stabgeom::test::seed() + 47);
  auto coefficient = [&] { return Q(std::uniform_int_distribution<long>(-4, 4)(rng)); };
  const int samples = 4000;
  const Q lo(-2), hi(2);
  const Q step = (hi - lo) / samples;
  int agreed = 0, explained = 0, curves_with_points = 0;
  const int rounds = stabgeom::test::scaled(200, 100);
  for (int round = 0; round < rounds; ++round) {
    const int dx = 2 + round % 3, dy = 3 + (round / 3) % 2;
    std::vector<Q> cx(static_cast<std::size_t>(dx) + 1), cy(static_cast<std::size_t>(dy) + 1);
    for (auto& q : cx) q = coefficient();
    for (auto& q : cy) q = coefficient();
    cx.back() = 1;
    cy.back() = sgn(cy.back()) == 0 ? Q(1) : cy.back();
    const geom::ParametricCurve c{Polynomial(cx), Polynomial(cy), Polynomial({Q(1)}), lo, hi};
    if (c.nx.degree() <= 0 || c.ny.degree() <= 0) continue;
    const auto exact = geom::find_self_intersections(c);
    if (exact.overlap) continue;  // a retraced curve: overlapping segments, nothing to compare
    std::vector<PointQ> v;
    double x0 = HUGE_VAL, x1 = -HUGE_VAL, y0 = HUGE_VAL, y1 = -HUGE_VAL;
    for (int k = 0; k <= samples; ++k) {
      const Q t = lo + step * k;
      v.push_back({c.nx.evaluate(t), c.ny.evaluate(t)});
      const double u = to_double(v.back().first), w = to_double(v.back().second);
      x0 = std::min(x0, u), x1 = std::max(x1, u), y0 = std::min(y0, w), y1 = std::max(y1, w);
    }
    const double tol = 1e-3 * std::hypot(x1 - x0, y1 - y0);
    const double h = to_double(step);
    const auto swept = geom::polyline_self_crossings(v);
    const auto analysis = geom::analyse_curve(c);
    if (!exact.points.empty()) ++curves_with_points;
    auto near = [&](double ax, double ay, double bx, double by) { return std::hypot(ax - bx, ay - by) <= tol; };
    auto explain_exact = [&](const geom::SelfIntersection& p) -> std::string {
      if (p.tangential) return "tangential";
      if (p.t2 - p.t1 < 4 * h) return "a loop smaller than the sampling";
      if (p.t1 - to_double(lo) < 4 * h || to_double(hi) - p.t2 < 4 * h) return "at the range's end";
      for (const auto& q : exact.points)
        if (&q != &p && near(p.x, p.y, q.x, q.y)) return "two double points within the tolerance";
      return "";
    };
    for (const auto& p : exact.points) {
      bool found = false;
      for (const auto& q : swept) found = found || near(p.x, p.y, to_double(q.first), to_double(q.second));
      if (found) {
        ++agreed;
        continue;
      }
      const std::string why = explain_exact(p);
      INFO("round " << round << ": exact double point at t1 = " << p.t1 << ", t2 = " << p.t2 << " (" << p.x << ", "
                    << p.y << ") has no polyline crossing");
      CHECK_FALSE(why.empty());
      ++explained;
    }
    for (const auto& q : swept) {
      const double qx = to_double(q.first), qy = to_double(q.second);
      bool found = false;
      std::string why;
      for (const auto& p : exact.points)
        if (near(p.x, p.y, qx, qy)) {
          found = true;
          if (!explain_exact(p).empty()) why = explain_exact(p);
        }
      if (found) continue;
      // A crossing of the polyline near a cusp, where chords of a sharp turn can cross,
      // or at an end of the range, which the exact finder excludes (the range is open).
      for (const auto& s : analysis.singular)
        if (near(s.x, s.y, qx, qy)) why = "near a cusp";
      for (const PointQ& e : {v.front(), v.back()})
        if (near(to_double(e.first), to_double(e.second), qx, qy)) why = "at the range's end";
      INFO("round " << round << ": polyline crossing at (" << qx << ", " << qy << ") of X = "
                    << geom::to_string(c.nx, "t") << ", Y = " << geom::to_string(c.ny, "t") << " has no exact double point");
      CHECK_FALSE(why.empty());
      ++explained;
    }
  }
  INFO(agreed << " agreed, " << explained << " explained");
  CHECK(curves_with_points >= 30 * rounds / 200);
  CHECK(agreed >= 30 * rounds / 200);
  CHECK(explained <= agreed / 4);
}
