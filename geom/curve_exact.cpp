// Self-intersections of rational parametric curves, with CGAL's bivariate algebraic
// kernel. One of the few translation units that pay for CGAL's algebraic headers.
#include "geom/detail/cgal_refine.hpp"  // before any CGAL header: it specialises one of their templates

#include <CGAL/Polynomial_traits_d.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include "geom/curve.hpp"
#include "geom/detail/cgal_bridge.hpp"
#include "geom/error.hpp"
#include "geom/stop.hpp"

namespace stabgeom::geom {
namespace {

using namespace detail;
// P2's inner variable is s = t1 + t2, its outer one p = t1 t2.
const P2& s_var() { return first_var(); }
const P2& p_var() { return second_var(); }

// h_m(t1, t2) = (t1^(m+1) - t2^(m+1)) / (t1 - t2) in s and p: h0 = 1, h1 = s,
// h_m = s h_(m-1) - p h_(m-2).
std::vector<P2> complete_symmetric(int m) {
  std::vector<P2> h{P2(1), s_var()};
  while (static_cast<int>(h.size()) <= m) h.push_back(s_var() * h[h.size() - 1] - p_var() * h[h.size() - 2]);
  return h;
}

// (f(t1) g(t2) - f(t2) g(t1)) / (t1 - t2) in s and p, times a positive integer:
// the sum over i > j of (f_i g_j - f_j g_i) p^j h_(i-j-1).
P2 symmetric_quotient(const Polynomial& f, const Polynomial& g) {
  const Z l = common_denominator({&f, &g});
  const int n = std::max(f.degree(), g.degree());
  const auto h = complete_symmetric(std::max(n, 1));
  P2 out(0);
  P2 p_power(1);
  for (int j = 0; j <= n; ++j) {
    for (int i = j + 1; i <= n; ++i) {
      const Q c = (f[i] * g[j] - f[j] * g[i]) * l * l;
      if (sgn(c) == 0) continue;
      STABGEOM_CHECK(c.get_den() == 1, "a coefficient scaled to an integer");
      out += constant(c.get_num()) * p_power * h[static_cast<std::size_t>(i - j - 1)];
    }
    p_power *= p_var();
  }
  return out;
}

// d(t1) d(t2) in s and p, with power sums q_k = t1^k + t2^k: q0 = 2, q1 = s,
// q_k = s q_(k-1) - p q_(k-2).
P2 symmetric_product(const Polynomial& d) {
  const Z l = common_denominator({&d});
  const int n = d.degree();
  std::vector<P2> q{P2(2), s_var()};
  while (static_cast<int>(q.size()) <= n) q.push_back(s_var() * q[q.size() - 1] - p_var() * q[q.size() - 2]);
  std::vector<P2> p_pow{P2(1)};
  for (int k = 1; k <= n; ++k) p_pow.push_back(p_pow.back() * p_var());
  P2 out(0);
  for (int i = 0; i <= n; ++i)
    for (int j = i; j <= n; ++j) {
      const Q c = d[i] * d[j] * l * l;
      if (sgn(c) == 0) continue;
      // i == j: d_i^2 p^i; i < j: d_i d_j p^i q_(j-i).
      out += constant(c.get_num()) * p_pow[static_cast<std::size_t>(i)] *
             (i == j ? P2(1) : q[static_cast<std::size_t>(j - i)]);
    }
  return out;
}

// A rational known to be an integer.
Z integer(const Q& q) {
  STABGEOM_CHECK(q.get_den() == 1, "a value scaled to an integer");
  return q.get_num();
}

// f with one variable fixed to a rational, as an integer polynomial in the other (times a
// positive rational): fix the inner variable s, or the outer p.
P1 scaled_univariate(const std::vector<Q>& coefficients) {
  Z l = 1;
  for (const Q& q : coefficients) mpz_lcm(l.get_mpz_t(), l.get_mpz_t(), q.get_den_mpz_t());
  std::vector<Integer> z;
  for (const Q& q : coefficients) z.push_back(Integer(integer(Q(q * l)).get_mpz_t()));
  return P1(z.begin(), z.end());
}
P1 fix_s(const P2& f, const Q& s) {
  std::vector<Q> c;
  for (int k = 0; k <= f.degree(); ++k) c.push_back(from_bound(f[k].evaluate(Bound(s.get_mpq_t()))));
  return scaled_univariate(c);
}
P1 fix_p(const P2& f, const Q& p) {
  std::vector<Q> c;
  Q pk = 1;
  for (int k = 0; k <= f.degree(); ++k, pk *= p)
    for (int i = 0; i <= f[k].degree(); ++i) {
      if (static_cast<int>(c.size()) <= i) c.resize(static_cast<std::size_t>(i) + 1);
      c[static_cast<std::size_t>(i)] += Q(mpz_class(f[k][i].mpz())) * pk;
    }
  return scaled_univariate(c);
}

// The sign of f at r. (CGAL 5.5's Sign_at_2 answers for the curve of f as it normalises
// it, which may be -f: its sign can come out flipped. Its zero test is sound; the sign is
// taken here from interval evaluation of f itself on ever finer boxes around r.)
CGAL::Sign sign_at(const AK2& ak, const P2& f, const AK2::Algebraic_real_2& r) {
  if (f.is_zero()) return CGAL::ZERO;
  if (ak.is_zero_at_2_object()(f, r)) return CGAL::ZERO;
  const auto approx_x = ak.approximate_absolute_x_2_object();
  const auto approx_y = ak.approximate_absolute_y_2_object();
  CGAL::internal::Interval_evaluate_2<P2, Bound> evaluate;
  for (long prec = 4;; prec *= 2) {
    poll_stop();
    const auto x = approx_x(r, prec);
    const auto y = approx_y(r, prec);
    const auto iv = evaluate(f, CGAL::make_array(x.first, x.second, y.first, y.second));
    const CGAL::Sign lo = CGAL::sign(iv.first);
    if (lo == CGAL::sign(iv.second) && lo != CGAL::ZERO) return lo;
  }
}

// One kernel for the process. Each Algebraic_curve_kernel_2 object owns caches that its
// destructor does not free, so a kernel per call would leak them; this one lives on.
const AK2& kernel() {
  static const AK2* const k = new AK2();
  return *k;
}

// Rational bounds lo <= sqrt(v) <= hi for rational v >= 0, within 2^-bits relative.
std::pair<Q, Q> sqrt_bounds(const Q& v, int bits) {
  if (sgn(v) <= 0) return {Q(0), Q(0)};
  // sqrt(n / d) = sqrt(n d) / d; scale by 4^bits and take integer square roots.
  Z m = v.get_num() * v.get_den();
  m <<= 2 * bits;
  Z r;
  mpz_sqrt(r.get_mpz_t(), m.get_mpz_t());
  const Z scale = v.get_den() << bits;
  auto ratio = [&](const Z& num) {
    Q q(num, scale);
    q.canonicalize();
    return q;
  };
  const Q lo = ratio(r);
  const Q hi = r * r == m ? lo : ratio(Z(r + 1));
  return {lo, hi};
}

// The cell [k 2^-prec, (k + 1) 2^-prec] of the dyadic grid that holds v, or [v, v] when v
// is a grid point, decided exactly. The kernel's own enclosures are its current isolating
// intervals, whose refinement depends on the order of earlier queries (and so on
// addresses): printed, or cut into breakpoints, they would differ from run to run.
template <class Approximate, class IsAt>
std::pair<Q, Q> grid_cell(const Approximate& approximate, const IsAt& is_at, long prec) {
  const Q g(Z(1), Z(1) << prec);
  auto cell_of = [&](const Q& q) {  // floor(q / g)
    Z k;
    mpz_fdiv_q(k.get_mpz_t(), Z(q.get_num() << prec).get_mpz_t(), q.get_den_mpz_t());
    return k;
  };
  for (long p = prec + 2;; p *= 2) {
    poll_stop();
    const auto [a, b] = approximate(p);
    const Z ka = cell_of(from_bound(a)), kb = cell_of(from_bound(b));
    if (ka == kb) {
      const Q c = Q(ka) * g;
      if (is_at(c)) return {c, c};
      return {c, c + g};
    }
    const Q c = Q(kb) * g;  // a grid point in (a, b]
    if (kb == ka + 1 && is_at(c)) return {c, c};
  }
}

// Enclosures of t1 < t2 = (s -+ sqrt(s^2 - 4p)) / 2 from the solution (s, p), refined until
// they are narrow (s^2 > 4p is known for the solutions kept, so this terminates). The same
// in every run: (s, p) are enclosed in grid cells (grid_cell), not in the kernel's intervals.
void enclose_parameters(const AK2& ak, const AK2::Algebraic_real_2& r, SelfIntersection& si) {
  const auto approx_x = ak.approximate_absolute_x_2_object();
  const auto approx_y = ak.approximate_absolute_y_2_object();
  const auto zero_at = ak.is_zero_at_2_object();
  const AK1 ak1;
  auto x_is = [&](const Q& c) { return ak1.compare_1_object()(r.x(), Real(to_bound(c))) == CGAL::EQUAL; };
  auto y_is = [&](const Q& c) {  // den y - num vanishes at r
    return zero_at(P2(P1(Integer(Z(-c.get_num()).get_mpz_t())), P1(Integer(c.get_den_mpz_t()))), r);
  };
  for (long prec = 64;; prec *= 2) {
    poll_stop();
    const auto [s_lo, s_hi] = grid_cell([&](long p) { return approx_x(r, static_cast<int>(p)); }, x_is, prec);
    const auto [p_lo, p_hi] = grid_cell([&](long p) { return approx_y(r, static_cast<int>(p)); }, y_is, prec);
    // s^2 over [s_lo, s_hi], then the discriminant's bounds.
    const Q a = s_lo * s_lo, b = s_hi * s_hi;
    Q sq_lo = std::min(a, b), sq_hi = std::max(a, b);
    if (sgn(s_lo) <= 0 && sgn(s_hi) >= 0) sq_lo = 0;
    const Q disc_lo = sq_lo - 4 * p_hi, disc_hi = sq_hi - 4 * p_lo;
    if (sgn(disc_lo) <= 0) continue;
    const auto [root_lo, unused_hi] = sqrt_bounds(disc_lo, static_cast<int>(prec));
    const auto [unused_lo, root_hi] = sqrt_bounds(disc_hi, static_cast<int>(prec));
    (void)unused_hi, (void)unused_lo;
    si.t1_lo = (s_lo - root_hi) / 2, si.t1_hi = (s_hi - root_lo) / 2;
    si.t2_lo = (s_lo + root_lo) / 2, si.t2_hi = (s_hi + root_hi) / 2;
    auto narrow = [](const Q& lo, const Q& hi) {
      return to_double(hi - lo) <= std::ldexp(1.0, -40) * (1 + std::fabs(to_double(lo)));
    };
    if (narrow(si.t1_lo, si.t1_hi) && narrow(si.t2_lo, si.t2_hi)) {
      // The product's isolating interval cut to p's cell: still only its root there, and
      // as narrow as the cell (the same in every run, as the cell is).
      if (p_lo == p_hi) {
        si.product.lo = si.product.hi = p_lo;
      } else {
        si.product.lo = std::max(si.product.lo, p_lo);
        si.product.hi = std::min(si.product.hi, p_hi);
      }
      return;
    }
  }
}

// Rationals strictly between consecutive sorted reals, and one beyond each end.
std::vector<Q> between(const AK1& ak, std::vector<Real> v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
  if (v.empty()) return {Q(0)};
  std::vector<Q> out;
  out.push_back(from_bound(v.front().low()) - 1);
  for (std::size_t i = 0; i + 1 < v.size(); ++i) out.push_back(from_bound(ak.bound_between_1_object()(v[i], v[i + 1])));
  out.push_back(from_bound(v.back().high()) + 1);
  return out;
}

void add_roots(const AK1& ak, const P1& u, std::vector<Real>& out) {
  if (CGAL::degree(u) > 0) ak.solve_1_object()(u, false, std::back_inserter(out));
}

// Whether the curve f(s, p) = 0 has a real point where `valid` holds, for conditions that
// are open sets bounded by the curves `bounds`: such points fill an arc, which meets a
// vertical line s = const between the critical s-values (where f's fibre changes or meets
// a bound) — or, on a component that is itself a vertical line s = s0, a horizontal line
// p = const between the p-values where the bounds cross it. Exact: every line is rational
// and every point on it an isolated algebraic number.
template <typename Valid>
bool has_valid_point(const P2& f, const std::vector<P2>& bounds, const Valid& valid) {
  const AK1 ak;
  using PT = CGAL::Polynomial_traits_d<P2>;
  // Non-vertical components: sweep in s.
  if (f.degree() > 0) {
    std::vector<Real> critical;
    add_roots(ak, f[f.degree()], critical);
    add_roots(ak, CGAL::resultant(f, CGAL::differentiate(f)), critical);
    for (const P2& c : bounds) {
      poll_stop();
      const P1 r = CGAL::resultant(f, c);
      if (!r.is_zero()) add_roots(ak, r, critical);
    }
    for (const Q& s : between(ak, critical)) {
      poll_stop();
      std::vector<Real> roots;
      add_roots(ak, fix_s(f, s), roots);
      for (const Real& p : roots)
        if (valid(true, s, p)) return true;
    }
  }
  // Vertical components s = s0: the content of f in p. Sweep in p along them.
  const P1 h = PT::Univariate_content_up_to_constant_factor()(f);
  if (CGAL::degree(h) > 0) {
    const P2 hs = P2(h);  // h(s) as a bivariate polynomial constant in p
    const P2 hs_swapped = PT::Swap()(hs, 0, 1);
    std::vector<Real> critical;
    for (const P2& c : bounds) {
      const P1 r = CGAL::resultant(PT::Swap()(c, 0, 1), hs_swapped);  // in p
      if (!r.is_zero()) add_roots(ak, r, critical);
    }
    for (const Q& p : between(ak, critical)) {
      std::vector<Real> roots;
      add_roots(ak, h, roots);
      for (const Real& s0 : roots)
        if (valid(false, p, s0)) return true;
    }
  }
  return false;
}

struct Condition {
  P2 f;
  bool nonzero_only;  // f != 0 rather than f > 0
};

}  // namespace

// Long on purpose (about 140 lines): one algorithm whose steps share the symmetric
// quotients, the conditions and CGAL's solutions: (1) the curve's two equations in
// s = t1 + t2, p = t1 t2, and the conditions that make (s, p) a real double point in the
// range; (2) infinitely many double points where a common factor meets the conditions,
// and the degenerate cases (a constant coordinate, both equations free of p); (3) the
// common solutions, each p-coordinate a root of res_s isolated once for all; (4) t1, t2
// and the point of each solution that meets the conditions, exact where the enclosures
// meet in simple rationals. Split into functions, each would take most of the others'
// state as arguments.
SelfIntersections find_self_intersections(const ParametricCurve& c) {
  SelfIntersections out;
  const P2 ex = symmetric_quotient(c.nx, c.d);
  const P2 ey = symmetric_quotient(c.ny, c.d);

  // Where a solution (s, p) is a double point: t1, t2 real and distinct, in the range,
  // away from poles.
  std::vector<Condition> conditions;
  conditions.push_back({s_var() * s_var() - P2(4) * p_var(), false});
  {
    const Q lo = c.t_lo;
    const Z den = lo.get_den();
    // (t1 - lo)(t2 - lo) = p - lo s + lo^2 > 0 and t1 + t2 - 2 lo > 0, times den^2, den.
    conditions.push_back({constant(Z(den * den)) * p_var() - constant(integer(Q(lo * den * den))) * s_var() +
                              constant(integer(Q(lo * lo * den * den))), false});
    conditions.push_back({constant(den) * s_var() - constant(integer(Q(2 * lo * den))), false});
  }
  if (c.t_hi) {
    const Q hi = *c.t_hi;
    const Z den = hi.get_den();
    conditions.push_back({constant(Z(den * den)) * p_var() - constant(integer(Q(hi * den * den))) * s_var() +
                              constant(integer(Q(hi * hi * den * den))), false});
    conditions.push_back({constant(integer(Q(2 * hi * den))) - constant(den) * s_var(), false});
  }
  conditions.push_back({symmetric_product(c.d), true});

  const AK1 ak1;
  const AK2& ak = kernel();
  auto valid_on_line = [&](bool fixed_is_s, const Q& value, const Real& other) {
    for (const Condition& k : conditions) {
      const P1 u = fixed_is_s ? fix_s(k.f, value) : fix_p(k.f, value);
      const CGAL::Sign sg = CGAL::degree(u) < 0 ? CGAL::ZERO : ak1.sign_at_1_object()(u, other);
      if (k.nonzero_only ? sg == CGAL::ZERO : sg != CGAL::POSITIVE) return false;
    }
    return true;
  };

  // Infinitely many double points when a common factor of the two equations has a real
  // point where the conditions hold (then a whole arc of them, the conditions being open).
  std::vector<P2> bounds;
  for (const Condition& k : conditions) bounds.push_back(k.f);
  auto arc_of_double_points = [&](const P2& common) {
    return has_valid_point(square_free(common), bounds, [&](bool fixed_is_s, const Q& value, const Real& other) {
      return valid_on_line(fixed_is_s, value, other);
    });
  };
  if (ex.is_zero() || ey.is_zero()) {
    // A constant coordinate: the curve lies on a line, and (t1, t2) is a double point
    // wherever the other coordinate repeats. It retraces a segment iff that happens on a
    // whole arc of pairs; otherwise (a coordinate monotone on the range) it has none.
    const P2& other = ex.is_zero() ? ey : ex;
    out.overlap = other.is_zero() || (CGAL::total_degree(other) > 0 && arc_of_double_points(other));
    return out;
  }
  const P2 g = CGAL::Polynomial_traits_d<P2>::Gcd_up_to_constant_factor()(ex, ey);
  P2 a = ex, b = ey;
  if (CGAL::total_degree(g) > 0) {
    a = CGAL::integral_division(ex, g);
    b = CGAL::integral_division(ey, g);
    out.overlap = arc_of_double_points(g);
  }
  if (CGAL::total_degree(a) == 0 || CGAL::total_degree(b) == 0) return out;
  // Both free of p: coprime polynomials in s alone have no common root (and CGAL's
  // solver, eliminating p, would meet a zero resultant).
  if (a.degree() == 0 && b.degree() == 0) return out;
  a = square_free(a);
  b = square_free(b);

  const P2 tangency = symmetric_quotient(c.nx.derivative() * c.d - c.nx * c.d.derivative(),
                                         c.ny.derivative() * c.d - c.ny * c.d.derivative());
  std::vector<std::pair<AK2::Algebraic_real_2, unsigned int>> solutions;
  ak.solve_2_object()(a, b, std::back_inserter(solutions));
  // The p-coordinate of a solution as a root of res_s(a, b), whose real roots are isolated
  // once for all solutions: the one whose isolating interval meets ever finer enclosures
  // of the solution's p. (CGAL's r.y() takes res_s(a, s_polynomial(s)) instead, of degree
  // deg_p(a) deg(s_polynomial): 546 against at most 182 at n = 30, and isolating its roots
  // was half of `curve` there.)
  std::optional<std::vector<Real>> p_roots;
  auto p_coordinate = [&](const AK2::Algebraic_real_2& r) {
    if (!p_roots) {
      using PT = CGAL::Polynomial_traits_d<P2>;
      const P1 eliminated = CGAL::make_square_free(CGAL::resultant(PT::Swap()(a, 0, 1), PT::Swap()(b, 0, 1)));
      STABGEOM_CHECK(!eliminated.is_zero(), "coprime equations for the double points");
      p_roots.emplace();
      ak1.solve_1_object()(eliminated, true, std::back_inserter(*p_roots));
    }
    const auto approx_y = ak.approximate_absolute_y_2_object();
    std::vector<const Real*> candidates;
    for (const Real& root : *p_roots) candidates.push_back(&root);
    for (long prec = 16;; prec *= 2) {
      // A pair, not a structured binding: clang 14 (the fuzz build's) captures no bindings.
      const auto y = approx_y(r, static_cast<int>(prec));
      const auto &lo = y.first, &hi = y.second;
      candidates.erase(std::remove_if(candidates.begin(), candidates.end(),
                                      [&](const Real* root) { return root->high() < lo || hi < root->low(); }),
                       candidates.end());
      STABGEOM_CHECK(!candidates.empty(), "the p-coordinate among the roots of the resultant");
      if (candidates.size() == 1) return *candidates.front();
    }
  };
  for (const auto& [r, mult] : solutions) {
    (void)mult;
    bool ok = true;
    for (const Condition& k : conditions) {
      const CGAL::Sign sg = sign_at(ak, k.f, r);
      if (k.nonzero_only ? sg == CGAL::ZERO : sg != CGAL::POSITIVE) ok = false;
    }
    if (!ok) continue;
    SelfIntersection si;
    const Real sr = r.x();
    si.sum = AlgebraicNumber{to_rational(sr.polynomial()), from_bound(sr.low()), from_bound(sr.high())};
    const Real pr = p_coordinate(r);
    si.product = AlgebraicNumber{to_rational(pr.polynomial()), from_bound(pr.low()), from_bound(pr.high())};
    enclose_parameters(ak, r, si);
    si.t1 = to_double((si.t1_lo + si.t1_hi) / 2);
    si.t2 = to_double((si.t2_lo + si.t2_hi) / 2);
    // Simple rationals inside the enclosures that meet exactly are the parameters
    // themselves (the enclosures isolate the pair): then t1, t2 and the point are exact.
    {
      const Q r1 = simplest_between(si.t1_lo, si.t1_hi), r2 = simplest_between(si.t2_lo, si.t2_hi);
      const Q d1 = c.d.evaluate(r1), d2 = c.d.evaluate(r2);
      if (sgn(d1) != 0 && sgn(d2) != 0 && Q(c.nx.evaluate(r1) / d1) == Q(c.nx.evaluate(r2) / d2) &&
          Q(c.ny.evaluate(r1) / d1) == Q(c.ny.evaluate(r2) / d2)) {
        si.t1_lo = si.t1_hi = r1;
        si.t2_lo = si.t2_hi = r2;
        si.t1 = to_double(r1);
        si.t2 = to_double(r2);
      }
    }
    // The point, from a rational inside t1's enclosure (exact there, then rounded).
    const Q t1 = (si.t1_lo + si.t1_hi) / 2;
    const Q den = c.d.evaluate(t1);
    si.x = to_double(Q(c.nx.evaluate(t1) / den));
    si.y = to_double(Q(c.ny.evaluate(t1) / den));
    si.tangential = !tangency.is_zero() && sign_at(ak, tangency, r) == CGAL::ZERO;
    out.points.push_back(si);
  }
  std::sort(out.points.begin(), out.points.end(), [](const auto& u, const auto& v) { return u.t1 < v.t1; });
  return out;
}

}  // namespace stabgeom::geom
