#include "geom/curve.hpp"

#include <algorithm>

#include "geom/error.hpp"
#include "geom/roots.hpp"

namespace stabgeom::geom {
namespace {

const Q kWidth = fraction(1, 1 << 24);

Polynomial wronskian(const Polynomial& f, const Polynomial& d) { return f.derivative() * d - f * d.derivative(); }

// Roots of p inside the curve's range, isolated.
std::vector<AlgebraicNumber> roots_in_range(const Polynomial& p, const ParametricCurve& c) {
  std::vector<AlgebraicNumber> out;
  if (p.degree() <= 0) return out;
  const Q hi = c.t_hi ? *c.t_hi : std::max(cauchy_bound(p), Q(c.t_lo + 1));
  for (const auto& [lo, up] : isolate_real_roots(p, c.t_lo, hi, kWidth)) out.push_back({p, lo, up});
  return out;
}

// Whether the root r of r.poly is also a root of q: it is then a root of gcd(r.poly, q),
// whose roots are among r.poly's, and r is the only one of those in (lo, hi].
bool is_root_of(const AlgebraicNumber& r, const Polynomial& q) {
  if (q.is_zero()) return true;
  if (r.lo == r.hi) return q.sign_at(r.lo) == 0;
  return count_real_roots(gcd(r.poly, q), r.lo, r.hi) > 0;
}

// A rational inside the isolating interval, for evaluating the curve point.
Q representative(const AlgebraicNumber& a) { return a.lo == a.hi ? a.lo : (a.lo + a.hi) / 2; }

SpecialPoint point_of(const ParametricCurve& c, const AlgebraicNumber& t) {
  SpecialPoint p{t, 0, 0};
  const Q s = representative(t);
  const Q den = c.d.evaluate(s);
  if (sgn(den) != 0) {
    p.x = to_double(c.nx.evaluate(s) / den);
    p.y = to_double(c.ny.evaluate(s) / den);
  }
  return p;
}

// p changes sign at its root r iff r has odd multiplicity: r is a root of p, p', ...,
// p^(m-1) and not of p^(m).
bool changes_sign(const Polynomial& p, const AlgebraicNumber& r) {
  int m = 0;
  for (Polynomial q = p; !q.is_zero() && is_root_of(r, q); q = q.derivative()) ++m;
  return m % 2 == 1;
}

}  // namespace

double AlgebraicNumber::approx() const { return to_double((lo + hi) / 2); }

ParametricCurve as_parametric(const DDecomposition& dd) {
  STABGEOM_CHECK(dd.has_curve(), "the D-decomposition has a curve");
  return {dd.n1, dd.n2, dd.d, Q(0), std::nullopt};
}

CurveAnalysis analyse_curve(const ParametricCurve& c) {
  CurveAnalysis a;
  const Polynomial gx = wronskian(c.nx, c.d), gy = wronskian(c.ny, c.d);
  const Polynomial w = gx * gy.derivative() - gy * gx.derivative();
  const Polynomial singular = gcd(gx, gy);

  for (const auto& t : roots_in_range(c.d, c)) a.poles.push_back(point_of(c, t));
  if (singular.degree() > 0)
    for (const auto& t : roots_in_range(singular, c)) a.singular.push_back(point_of(c, t));
  auto regular_roots = [&](const Polynomial& p) {
    std::vector<SpecialPoint> out;
    for (const auto& t : roots_in_range(p, c))
      if (!is_root_of(t, c.d) && !(singular.degree() > 0 && is_root_of(t, singular))) out.push_back(point_of(c, t));
    return out;
  };
  if (!gx.is_zero()) a.vertical_tangents = regular_roots(gx);
  if (!gy.is_zero()) a.horizontal_tangents = regular_roots(gy);

  a.straight = w.is_zero();
  std::vector<AlgebraicNumber> breaks;
  if (!a.straight) {
    for (const auto& t : roots_in_range(w, c)) {
      const bool at_singular = singular.degree() > 0 && is_root_of(t, singular);
      if (!at_singular && !is_root_of(t, c.d) && changes_sign(w, t)) a.inflections.push_back(point_of(c, t));
    }
    for (const auto& p : a.inflections) breaks.push_back(p.t);
  }
  for (const auto& p : a.singular) breaks.push_back(p.t);
  for (const auto& p : a.poles) breaks.push_back(p.t);
  std::sort(breaks.begin(), breaks.end(), [](const AlgebraicNumber& x, const AlgebraicNumber& y) { return x.hi < y.hi; });
  a.arc_breaks = breaks;

  // One rational per arc: between consecutive breaks' intervals (disjoint by isolation
  // within each polynomial; across polynomials, refine until separated).
  std::vector<Q> probes;
  Q left = c.t_lo;
  for (std::size_t k = 0; k <= breaks.size(); ++k) {
    const Q right = k < breaks.size() ? breaks[k].lo : (c.t_hi ? *c.t_hi : left + 2 + abs(left));
    Q probe = (left + right) / 2;
    if (k == breaks.size() && !c.t_hi) probe = left + 1;
    probes.push_back(probe);
    if (k < breaks.size()) left = breaks[k].hi;
  }
  for (const Q& t : probes) {
    // Skip exact zeros of w at a probe (a non-crossing root): step aside a little.
    Q s = t;
    for (int i = 0; i < 8 && !a.straight && w.sign_at(s) == 0; ++i) s += fraction(1, 1 << (20 + i));
    a.arc_curvature_sign.push_back(a.straight ? 0 : w.sign_at(s));
  }
  return a;
}

std::optional<ExactCurvature> curvature_at(const ParametricCurve& c, const Q& t) {
  const Q d = c.d.evaluate(t);
  if (sgn(d) == 0) return std::nullopt;
  const Polynomial gx = wronskian(c.nx, c.d), gy = wronskian(c.ny, c.d);
  const Q xp = gx.evaluate(t) / (d * d), yp = gy.evaluate(t) / (d * d);
  const Q speed2 = xp * xp + yp * yp;
  if (sgn(speed2) == 0) return std::nullopt;
  const Polynomial w = gx * gy.derivative() - gy * gx.derivative();
  const Q d2 = d * d;
  const Q cross = w.evaluate(t) / (d2 * d2);  // X'Y'' - Y'X''
  return ExactCurvature{cross * cross / (speed2 * speed2 * speed2), sgn(cross)};
}

}  // namespace stabgeom::geom
