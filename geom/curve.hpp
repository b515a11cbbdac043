// Exact analysis of plane parametric curves t -> (X(t), Y(t)) = (nx(t), ny(t)) / d(t)
// with rational polynomials, over an open parameter range (t_lo, t_hi).
//
// Everything here is univariate and exact: special parameters are real roots of
// polynomials derived from nx, ny, d, isolated by Sturm sequences (roots.hpp):
//  - X' = gx / d^2 and Y' = gy / d^2 with gx = nx' d - nx d', gy = ny' d - ny d';
//  - singular points (cusps): common roots of gx and gy, i.e. roots of gcd(gx, gy);
//  - vertical / horizontal tangents: roots of gx / gy that are not singular;
//  - X'Y'' - Y'X'' = w / d^4 with w = gx gy' - gy gx', so the curvature has the sign of w
//    and inflections are the odd-multiplicity roots of w at regular points.
//
// Self-intersections are bivariate (curve_exact.cpp, CGAL's algebraic kernel): a double
// point t1 != t2 solves (X(t1) - X(t2)) / (t1 - t2) = (Y(t1) - Y(t2)) / (t1 - t2) = 0, which
// is symmetric in t1, t2 and so a system in s = t1 + t2 and p = t1 t2; its real solutions
// with s^2 > 4p (t1, t2 real and distinct) inside the range are the double points.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "geom/polynomial.hpp"
#include "geom/section.hpp"

namespace stabgeom::geom {

struct ParametricCurve {
  Polynomial nx, ny, d;  // d non-zero
  Q t_lo;                 // the range is (t_lo, t_hi); t_hi absent means +infinity
  std::optional<Q> t_hi;
};

// The D-curve of a decomposition, parametrised by x = ω² in (0, inf).
// Precondition: dd.has_curve().
ParametricCurve as_parametric(const DDecomposition& dd);

// A real algebraic number: the only root of `poly` in (lo, hi], or exactly lo == hi.
struct AlgebraicNumber {
  Polynomial poly;
  Q lo, hi;
  double approx() const;
};

struct SpecialPoint {
  AlgebraicNumber t;
  double x = 0, y = 0;  // the curve point, rounded
};

struct CurveAnalysis {
  std::vector<SpecialPoint> singular;             // X' = Y' = 0 (cusps and higher)
  std::vector<SpecialPoint> vertical_tangents;    // X' = 0, Y' != 0
  std::vector<SpecialPoint> horizontal_tangents;  // Y' = 0, X' != 0
  std::vector<SpecialPoint> inflections;          // the curvature changes sign
  std::vector<SpecialPoint> poles;                // d = 0: the curve leaves to infinity
  // The sign of the curvature on each open arc between consecutive special parameters
  // (singular points, inflections, poles) and the range ends: +1 turning left
  // (counter-clockwise), -1 right, 0 a straight arc. arc_breaks[k] separates arcs k, k+1.
  std::vector<int> arc_curvature_sign;
  std::vector<AlgebraicNumber> arc_breaks;
  bool straight = false;  // w is identically zero: the curve is (part of) a line
};

CurveAnalysis analyse_curve(const ParametricCurve& c);

struct SelfIntersection {
  AlgebraicNumber sum;      // s = t1 + t2, exact
  AlgebraicNumber product;  // p = t1 t2, exact
  // t1 < t2 are the roots of t^2 - s t + p: certified rational enclosures [lo, hi] of
  // width <= 2^-40 (1 + |t|), derived from the exact s and p (refinable through them).
  Q t1_lo, t1_hi, t2_lo, t2_hi;
  double t1 = 0, t2 = 0, x = 0, y = 0;  // rounded
  bool tangential = false;  // the two branches touch (parallel tangents)
};

struct SelfIntersections {
  std::vector<SelfIntersection> points;  // sorted by t1
  // The curve retraces itself: the two equations share a factor with real solutions in
  // the range, so there are infinitely many double points (not counted in `points`).
  bool overlap = false;
};

SelfIntersections find_self_intersections(const ParametricCurve& c);

// The exact squared curvature and its sign at a regular rational parameter t:
// K^2 = (X'Y'' - Y'X'')^2 / (X'^2 + Y'^2)^3. Empty at a pole or a singular point.
struct ExactCurvature {
  Q squared;
  int sign = 0;
};
std::optional<ExactCurvature> curvature_at(const ParametricCurve& c, const Q& t);

}  // namespace stabgeom::geom
