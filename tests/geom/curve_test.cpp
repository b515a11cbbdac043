#include <catch2/catch.hpp>

#include "geom/curve.hpp"
#include "geom/region.hpp"
#include "geom/roots.hpp"
#include "geom/section.hpp"
#include "tests/support/polynomials.hpp"

using stabgeom::fraction;
using stabgeom::Q;
using stabgeom::geom::ParametricCurve;
using stabgeom::geom::Polynomial;
namespace geom = stabgeom::geom;
using stabgeom::test::poly;

namespace {
const Polynomial one = poly({Q(1)});
const Polynomial t_ = poly({Q(0), Q(1)});
}  // namespace

TEST_CASE("the n = 4 D-curve (a parabola) has no cusp and no inflection", "[geom][curve]") {
  // a2 = a3 = a4 = 1: (a0, a1) = (x - x^2, x), x > 0.
  const ParametricCurve c{poly({Q(0), Q(1), Q(-1)}), t_, one, Q(0), std::nullopt};
  const auto a = geom::analyse_curve(c);
  CHECK(a.singular.empty());
  CHECK(a.inflections.empty());
  CHECK(a.poles.empty());
  REQUIRE(a.vertical_tangents.size() == 1);  // X' = 1 - 2x = 0 at x = 1/2, the vertex
  CHECK(a.vertical_tangents[0].t.lo <= fraction(1, 2));
  CHECK(fraction(1, 2) <= a.vertical_tangents[0].t.hi);
  CHECK(a.vertical_tangents[0].x == Approx(0.25));
  CHECK(a.horizontal_tangents.empty());
  CHECK(a.arc_curvature_sign == std::vector<int>{1});  // w = 2 > 0 everywhere
}

TEST_CASE("the semicubical parabola has a cusp at t = 0", "[geom][curve]") {
  const ParametricCurve c{poly({Q(0), Q(0), Q(1)}), poly({Q(0), Q(0), Q(0), Q(1)}), one, Q(-1), Q(1)};
  const auto a = geom::analyse_curve(c);
  REQUIRE(a.singular.size() == 1);
  CHECK(a.singular[0].t.lo <= 0);
  CHECK(0 <= a.singular[0].t.hi);
  CHECK(a.inflections.empty());  // w = 6 t^2 does not change sign
  CHECK(a.vertical_tangents.empty());
  CHECK(a.horizontal_tangents.empty());
}

TEST_CASE("the cubic (t, t^3) has an inflection at t = 0", "[geom][curve]") {
  const ParametricCurve c{t_, poly({Q(0), Q(0), Q(0), Q(1)}), one, Q(-2), Q(2)};
  const auto a = geom::analyse_curve(c);
  REQUIRE(a.inflections.size() == 1);
  CHECK(a.inflections[0].t.lo == 0);
  CHECK(a.inflections[0].t.hi == 0);
  CHECK(a.arc_curvature_sign == std::vector<int>{-1, 1});
  CHECK(a.singular.empty());
}

TEST_CASE("a pole splits the curve and is reported", "[geom][curve]") {
  // (1/t, t) on (-1, 1): d = t.
  const ParametricCurve c{one, poly({Q(0), Q(0), Q(1)}), t_, Q(-1), Q(1)};
  const auto a = geom::analyse_curve(c);
  REQUIRE(a.poles.size() == 1);
  CHECK(a.arc_curvature_sign.size() == 2);
}

TEST_CASE("the exact curvature of the rational unit circle is 1", "[geom][curve]") {
  // ((1 - t^2), 2t) / (1 + t^2): the unit circle, counter-clockwise.
  const ParametricCurve c{poly({Q(1), Q(0), Q(-1)}), poly({Q(0), Q(2)}), poly({Q(1), Q(0), Q(1)}), Q(-10), Q(10)};
  for (const Q& t : {Q(0), fraction(1, 3), Q(-2), fraction(7, 5)}) {
    const auto k = geom::curvature_at(c, t);
    REQUIRE(k);
    CHECK(k->squared == 1);
    CHECK(k->sign == 1);
  }
  const auto a = geom::analyse_curve(c);
  CHECK(a.inflections.empty());
  CHECK(a.singular.empty());
  CHECK(a.arc_curvature_sign == std::vector<int>{1});
  REQUIRE(a.vertical_tangents.size() == 1);  // X' = 0 at t = 0, the point (1, 0)
  CHECK(a.vertical_tangents[0].x == Approx(1.0));
  REQUIRE(a.horizontal_tangents.size() == 2);  // t = ±1, the points (0, ±1)
}

TEST_CASE("a straight parametric line has zero curvature", "[geom][curve]") {
  const ParametricCurve c{t_, poly({Q(0), Q(2)}), one, Q(0), std::nullopt};
  const auto a = geom::analyse_curve(c);
  CHECK(a.straight);
  CHECK(a.arc_curvature_sign == std::vector<int>{0});
  const auto k = geom::curvature_at(c, Q(3));
  REQUIRE(k);
  CHECK(k->squared == 0);
  CHECK_FALSE(geom::curvature_at(ParametricCurve{poly({Q(0), Q(0), Q(1)}), poly({Q(0), Q(0), Q(0), Q(1)}), one, Q(-1), Q(1)}, Q(0)));
}

TEST_CASE("the nodal cubic has one double point, at t = -1 and t = 1", "[geom][curve][self-intersection]") {
  // (t^2 - 1, t^3 - t) passes through the origin at t = ±1.
  const ParametricCurve c{poly({Q(-1), Q(0), Q(1)}), poly({Q(0), Q(-1), Q(0), Q(1)}), one, Q(-2), Q(2)};
  const auto si = geom::find_self_intersections(c);
  CHECK_FALSE(si.overlap);
  REQUIRE(si.points.size() == 1);
  const auto& p = si.points[0];
  CHECK(p.t1 == Approx(-1.0));
  CHECK(p.t2 == Approx(1.0));
  CHECK(p.x == Approx(0.0).margin(1e-12));
  CHECK(p.y == Approx(0.0).margin(1e-12));
  CHECK(p.sum.lo <= 0);
  CHECK(0 <= p.sum.hi);
  CHECK_FALSE(p.tangential);
  // Outside the range the node is not there.
  const ParametricCurve half{c.nx, c.ny, c.d, Q(0), Q(2)};
  CHECK(geom::find_self_intersections(half).points.empty());
}

TEST_CASE("the n = 4 parabola and the circle arc do not self-intersect", "[geom][curve][self-intersection]") {
  const ParametricCurve parabola{poly({Q(0), Q(1), Q(-1)}), t_, one, Q(0), std::nullopt};
  const auto a = geom::find_self_intersections(parabola);
  CHECK(a.points.empty());
  CHECK_FALSE(a.overlap);
  const ParametricCurve circle{poly({Q(1), Q(0), Q(-1)}), poly({Q(0), Q(2)}), poly({Q(1), Q(0), Q(1)}), Q(-10), Q(10)};
  const auto b = geom::find_self_intersections(circle);
  CHECK(b.points.empty());
  CHECK_FALSE(b.overlap);
}

TEST_CASE("a curve that retraces itself is an overlap, not a count", "[geom][curve][self-intersection]") {
  // (t^2, t^4) on (-1, 1): t and -t give the same point.
  const ParametricCurve c{poly({Q(0), Q(0), Q(1)}), poly({Q(0), Q(0), Q(0), Q(0), Q(1)}), one, Q(-1), Q(1)};
  const auto si = geom::find_self_intersections(c);
  CHECK(si.overlap);
  // On (0, 1) it does not retrace.
  const ParametricCurve half{c.nx, c.ny, c.d, Q(0), Q(1)};
  CHECK_FALSE(geom::find_self_intersections(half).overlap);
}

TEST_CASE("a curve on a line retraces only where its other coordinate turns", "[geom][curve][self-intersection]") {
  // (1, t) and (t^3, 0): monotone along the line, no double point at all (the Schur
  // triangle's D-curve, a0 = 1, is such a segment).
  const ParametricCurve vertical{poly({Q(1)}), poly({Q(0), Q(1)}), one, Q(0), std::nullopt};
  const auto v = geom::find_self_intersections(vertical);
  CHECK_FALSE(v.overlap);
  CHECK(v.points.empty());
  const ParametricCurve horizontal{poly({Q(0), Q(0), Q(0), Q(1)}), poly({Q(0)}), one, Q(-1), Q(1)};
  CHECK_FALSE(geom::find_self_intersections(horizontal).overlap);
  // (2, t^2) on (-1, 1) runs down the line and back up: an overlap; on (0, 1) it does not.
  const ParametricCurve folded{poly({Q(2)}), poly({Q(0), Q(0), Q(1)}), one, Q(-1), Q(1)};
  CHECK(geom::find_self_intersections(folded).overlap);
  const ParametricCurve half{folded.nx, folded.ny, one, Q(0), Q(1)};
  CHECK_FALSE(geom::find_self_intersections(half).overlap);
}

TEST_CASE("a short arc run out and back is an overlap, however small", "[geom][curve][self-intersection]") {
  // The n = 5 (a0, a1) D-curve with a2 = a3 = 77/115, a4 = a5 = 1: both coordinates are
  // a x - x^2, so the curve runs along a0 = a1 to x = a/2 and back. The double points
  // (x1 + x2 = a, x1 x2 < a^2 / 4) fill a window of p = x1 x2 narrower than 0.12: an early
  // version sampled p on a coarse grid and missed it (found by nik22.n5.lemma2.corrected).
  const Q a = fraction(77, 115);
  const ParametricCurve c{poly({Q(0), a, Q(-1)}), poly({Q(0), a, Q(-1)}), one, Q(0), std::nullopt};
  CHECK(geom::find_self_intersections(c).overlap);
  // A vertical-line factor in (s, p): (t^2 - t, t^2 - t) on (0, 1) retraces about t = 1/2.
  const ParametricCurve d{poly({Q(0), Q(-1), Q(1)}), poly({Q(0), Q(-1), Q(1)}), one, Q(0), Q(1)};
  CHECK(geom::find_self_intersections(d).overlap);
  // Shifted so that the turning point t = 1/2 lies outside (1, 2): no retrace there.
  const ParametricCurve e{d.nx, d.ny, one, Q(1), Q(2)};
  CHECK_FALSE(geom::find_self_intersections(e).overlap);
}

TEST_CASE("coordinates quadratic in t give conditions free of t1 t2", "[geom][curve][self-intersection]") {
  // (2t - t^2, t - t^2): the divided differences are 2 - s and 1 - s, two parallel lines
  // in (s, p) with no common point. (CGAL's solver met a zero resultant here once: the
  // n = 5 (a0, a1) D-curve with mu2 = 2.)
  const ParametricCurve c{poly({Q(0), Q(2), Q(-1)}), poly({Q(0), Q(1), Q(-1)}), one, Q(0), std::nullopt};
  const auto si = geom::find_self_intersections(c);
  CHECK(si.points.empty());
  CHECK_FALSE(si.overlap);
  // One of them free of p: (2t - t^2, t^3) has s = 2, p = 4, complex t: no double point.
  const ParametricCurve d{c.nx, poly({Q(0), Q(0), Q(0), Q(1)}), one, Q(-4), Q(4)};
  CHECK(geom::find_self_intersections(d).points.empty());
}

TEST_CASE("a figure-eight's tangential contact is labelled", "[geom][curve][self-intersection]") {
  // Two crossings of the lemniscate-like (t^2 - 1, t (t^2 - 1)^2)... simpler: the curve
  // (t^2, t^3 - t)^: X(t1) = X(t2) gives t2 = -t1; Y(-t) = -Y(t) = Y(t) gives t^3 = t.
  // A tangential self-contact: (t^2, t^4 - t^2)? X even, Y even: overlap. Use
  // (t^2 - 1, (t^2 - 1)^2 t): at t = ±1 both branches pass (0, 0) with Y' = 0: tangent.
  const Polynomial u = poly({Q(-1), Q(0), Q(1)});
  const ParametricCurve c{u, u * u * t_, one, Q(-2), Q(2)};
  const auto si = geom::find_self_intersections(c);
  REQUIRE(si.points.size() == 1);
  CHECK(si.points[0].tangential);
}

TEST_CASE("a double point's exact t1 t2 is narrow and rounds to t1 times t2", "[geom][curve][self-intersection]") {
  // The (a0, a1) D-curve of (s + 1)^16 has one double point. Its product p = t1 t2 is
  // printed as an algebraic number and rounded (curve --json: t1_times_t2_exact,
  // t1_times_t2). It used to carry the coarse isolating interval (0, 1/16] of a resultant
  // of degree 80, so that the rounded value, its midpoint, was 0.031 for t1 t2 = 0.00126.
  std::vector<Q> c;
  Q b = 1;
  for (int k = 0; k <= 16; ++k) {
    c.push_back(b);
    b = b * (16 - k) / (k + 1);
  }
  const auto si = geom::find_self_intersections(geom::as_parametric(geom::decompose(geom::Section::coefficient_plane(c, 0, 1))));
  REQUIRE(si.points.size() == 1);
  const auto& p = si.points[0];
  const Q t1t2_lo = p.t1_lo * p.t2_lo, t1t2_hi = p.t1_hi * p.t2_hi;  // t1, t2 > 0
  REQUIRE(sgn(p.t1_lo) > 0);
  CHECK(p.product.lo <= t1t2_hi);
  CHECK(t1t2_lo <= p.product.hi);
  CHECK(geom::has_root_in(p.product.poly, p.product.lo, p.product.hi));
  CHECK(p.product.hi - p.product.lo <= fraction(1, 1L << 60));
  CHECK(p.product.approx() == Approx(p.t1 * p.t2).epsilon(1e-12));
  CHECK(p.sum.approx() == Approx(p.t1 + p.t2).epsilon(1e-12));
}
