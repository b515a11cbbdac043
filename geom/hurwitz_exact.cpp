// The exact root-count tests: one algorithm, written once over the coefficient ring.
//
// With P(jω) = R(ω) + j I(ω), the argument principle gives, for the part Pq of P without
// roots on the axis or pairs symmetric about the origin,
//   deg Pq - 2 rhp(Pq) = -Ind(I/R)   (n even)     = +Ind(R/I)   (n odd),
// where Ind is the Cauchy index over the real line of the proper one of the two fractions.
// The generalised Sturm chain f0 = higher, f1 = lower, f(k+1) = -rem(f(k-1), f(k)) gives
// Ind(f1/f0) = V(-inf) - V(+inf) and ends in G = gcd(R, I) = h(jω), where h = gcd(P(s), P(-s))
// holds exactly the axis roots and the symmetric pairs. The axis roots are G's real roots.
#include <utility>
#include <vector>

#include "geom/error.hpp"
#include "geom/hurwitz.hpp"
#include "geom/stop.hpp"

namespace stabgeom::geom {
namespace {

template <class T>
using Poly = std::vector<T>;  // ascending; trimmed (back() != 0) unless empty

template <class T>
void trim(Poly<T>& p) {
  while (!p.empty() && sgn(p.back()) == 0) p.pop_back();
}

template <class T>
int degree(const Poly<T>& p) {
  return static_cast<int>(p.size()) - 1;
}

template <class T>
Poly<T> derivative(const Poly<T>& p) {
  Poly<T> d;
  for (std::size_t k = 1; k < p.size(); ++k) d.push_back(p[k] * static_cast<unsigned long>(k));
  return d;
}

// The integers: pseudo-remainders by a positive multiplier, then the positive content is
// divided out. Every polynomial of the chain is a positive multiple of the true one, so
// every sign, and so every sign variation, is the same.
struct IntegerRing {
  using T = Z;

  static void normalise(Poly<T>& a) {
    Z g = 0;
    for (const Z& c : a) {
      mpz_gcd(g.get_mpz_t(), g.get_mpz_t(), c.get_mpz_t());
      if (g == 1) return;
    }
    if (g > 1)
      for (Z& c : a) mpz_divexact(c.get_mpz_t(), c.get_mpz_t(), g.get_mpz_t());
  }

  // a <- (positive multiple of) a mod b, normalised. Precondition: b non-zero.
  static void remainder(Poly<T>& a, const Poly<T>& b) {
    const int db = degree(b);
    const Z& lb = b.back();
    const Z abs_lb = abs(lb);
    const int sign_lb = sgn(lb);
    Z t;
    while (degree(a) >= db) {
      poll_stop();
      // a <- |lb| a - sgn(lb) la s^k b: the leading term cancels.
      const std::size_t shift = static_cast<std::size_t>(degree(a) - db);
      const Z la = sign_lb > 0 ? Z(a.back()) : Z(-a.back());
      for (Z& c : a) c *= abs_lb;
      for (std::size_t i = 0; i < b.size(); ++i) {
        t = la * b[i];
        a[shift + i] -= t;
      }
      STABGEOM_CHECK(sgn(a.back()) == 0, "the top coefficient vanishes where the degree drops");
      a.pop_back();
      trim(a);
    }
    normalise(a);
  }
};

// The rationals: exact remainders, scaled so that the leading coefficient is ±1.
struct RationalField {
  using T = Q;

  static void normalise(Poly<T>& a) {
    if (a.empty()) return;
    const Q scale = abs(a.back());
    if (scale != 1)
      for (Q& c : a) c /= scale;
  }

  static void remainder(Poly<T>& a, const Poly<T>& b) {
    const int db = degree(b);
    Q f;
    while (degree(a) >= db) {
      poll_stop();
      const std::size_t shift = static_cast<std::size_t>(degree(a) - db);
      f = a.back() / b.back();
      for (std::size_t i = 0; i < b.size(); ++i) a[shift + i] -= f * b[i];
      a.pop_back();
      trim(a);
    }
    normalise(a);
  }
};

template <class T>
int sign_at_plus_infinity(const Poly<T>& p) {
  return sgn(p.back());
}
template <class T>
int sign_at_minus_infinity(const Poly<T>& p) {
  return degree(p) % 2 == 0 ? sgn(p.back()) : -sgn(p.back());
}

template <class T>
struct ChainResult {
  int index = 0;   // V(-inf) - V(+inf)
  Poly<T> last;    // the last non-zero element: gcd(f0, f1) up to a positive factor
};

// Precondition: f0 non-zero.
template <class Ring>
ChainResult<typename Ring::T> sturm_chain(Poly<typename Ring::T> f0, Poly<typename Ring::T> f1) {
  STABGEOM_CHECK(!f0.empty(), "a non-empty Sturm sequence");
  int v_minus = 0, v_plus = 0;
  int prev_minus = sign_at_minus_infinity(f0), prev_plus = sign_at_plus_infinity(f0);
  while (!f1.empty()) {
    poll_stop();
    const int s_minus = sign_at_minus_infinity(f1), s_plus = sign_at_plus_infinity(f1);
    v_minus += s_minus != prev_minus;
    v_plus += s_plus != prev_plus;
    prev_minus = s_minus;
    prev_plus = s_plus;
    Ring::remainder(f0, f1);
    for (auto& c : f0) c = -c;
    std::swap(f0, f1);
  }
  return {v_minus - v_plus, std::move(f0)};
}

// Real roots of g counted with multiplicity: a root of multiplicity m is a root of the
// first m polynomials of g, gcd(g, g'), gcd of that with its derivative, ...; each
// polynomial's distinct real roots are counted by its Sturm chain, which ends in the next.
template <class Ring>
int real_roots_with_multiplicity(Poly<typename Ring::T> g) {
  int total = 0;
  while (degree(g) > 0) {
    auto chain = sturm_chain<Ring>(g, derivative(g));
    total += chain.index;
    g = std::move(chain.last);
  }
  return total;
}

// Precondition: a trimmed, non-empty, a[0] != 0, a.back() > 0.
template <class Ring>
RootCounts count_nonzero_roots(const Poly<typename Ring::T>& a) {
  using T = typename Ring::T;
  const int n = degree(a);
  if (n == 0) return {};
  // R(ω) = a0 - a2 ω^2 + a4 ω^4 - ..., I(ω) = a1 ω - a3 ω^3 + ...
  Poly<T> re(a.size()), im(a.size());
  for (int k = 0; k <= n; ++k) {
    const bool negate = (k / 2) % 2 == 1;
    Poly<T>& target = k % 2 == 0 ? re : im;
    target[static_cast<std::size_t>(k)] = negate ? T(-a[static_cast<std::size_t>(k)]) : a[static_cast<std::size_t>(k)];
  }
  trim(re);
  trim(im);
  const bool even = n % 2 == 0;
  auto chain = even ? sturm_chain<Ring>(std::move(re), std::move(im))
                    : sturm_chain<Ring>(std::move(im), std::move(re));
  const int d_common = degree(chain.last);  // deg h, even
  const int axis = real_roots_with_multiplicity<Ring>(std::move(chain.last));
  const int n_q = n - d_common;
  const int twice_rhp_q = even ? n_q + chain.index : n_q - chain.index;
  STABGEOM_CHECK(twice_rhp_q % 2 == 0 && twice_rhp_q >= 0 && twice_rhp_q <= 2 * n_q, "the Cauchy index gives a whole root count");
  STABGEOM_CHECK((d_common - axis) % 2 == 0 && axis <= d_common, "the common factor splits into axis roots and symmetric pairs");
  const int pairs = (d_common - axis) / 2;  // h's off-axis roots: half right, half left
  const int rhp_q = twice_rhp_q / 2;
  return {rhp_q + pairs, axis, n_q - rhp_q + pairs};
}

// The regular case, fraction-free. Row k of the Routh scheme times the Hurwitz determinant
// Δ(k-1) is an integer row r(k), and
//   r(m)[j] = (r(m-1)[0] r(m-2)[j+1] - r(m-2)[0] r(m-1)[j+1]) / Δ(m-3)   (exact division),
// with Δ(-1) = Δ0 = 1, so that the first column is a_n, Δ1, Δ2, ..., Δn. The Routh column
// is a_n, Δ1, Δ2/Δ1, ..., Δn/Δ(n-1); its sign changes are the roots on the right.
// Returns false when some Δk is zero (a degenerate case), leaving it to the Sturm chain.
// Precondition: a[0] != 0, a.back() > 0, degree >= 1.
bool routh_fraction_free_regular(const Poly<Z>& a, RootCounts& out) {
  const int n = degree(a);
  const auto width = static_cast<std::size_t>(n / 2 + 1);
  // Scratch rows kept per thread: their integers keep their limbs from call to call.
  thread_local Poly<Z> upper, lower;  // rows m-1 and m
  if (upper.size() < width) {
    upper.resize(width);
    lower.resize(width);
  }
  for (std::size_t j = 0; j < width; ++j) {
    const int k = n - 2 * static_cast<int>(j);
    upper[j] = a[static_cast<std::size_t>(k)];
    if (k >= 1) lower[j] = a[static_cast<std::size_t>(k - 1)];
    else lower[j] = 0;
  }
  thread_local Z delta_before, delta_last, head, t;  // Δ(m-2), Δ(m-1)
  delta_before = 1;
  delta_last = 1;
  int changes = 0, rho_sign = 1;  // ρ0 = a_n > 0
  for (int m = 1;; ++m) {
    poll_stop();  // rows of a degree-200 scheme hold numbers of many thousand digits
    // lower is row m: its first entry is Δm; ρm = Δm / Δ(m-1).
    const int d = sgn(lower[0]);
    if (d == 0) return false;
    const int rho = d * sgn(delta_last);
    changes += rho != rho_sign;
    rho_sign = rho;
    if (m == n) break;
    // Row m+1 divides by Δ(m-2); then Δ(m-1), Δm become the two last.
    const Z& divisor = delta_before;
    head = upper[0];  // upper[0] is overwritten first
    for (std::size_t j = 0; j + 1 < width; ++j) {
      mpz_mul(t.get_mpz_t(), lower[0].get_mpz_t(), upper[j + 1].get_mpz_t());
      mpz_submul(t.get_mpz_t(), head.get_mpz_t(), lower[j + 1].get_mpz_t());
      STABGEOM_DEBUG_CHECK(mpz_divisible_p(t.get_mpz_t(), divisor.get_mpz_t()), "the fraction-free step divides exactly");
      mpz_divexact(upper[j].get_mpz_t(), t.get_mpz_t(), divisor.get_mpz_t());
    }
    upper[width - 1] = 0;
    std::swap(delta_before, delta_last);
    delta_last = lower[0];
    std::swap(upper, lower);
  }
  out = {changes, 0, n - changes};
  return true;
}

[[noreturn]] void zero_polynomial() {
  fail("zero-polynomial", "", "", "the zero polynomial has no root count",
       "a polynomial with a non-zero coefficient");
}

// Drops the roots at s = 0 (low zero coefficients) and makes the leading coefficient
// positive. Returns the number of roots at zero.
template <class T>
int strip_zero_roots(Poly<T>& a) {
  std::size_t z = 0;
  while (z < a.size() && sgn(a[z]) == 0) ++z;
  a.erase(a.begin(), a.begin() + static_cast<std::ptrdiff_t>(z));
  if (sgn(a.back()) < 0)
    for (T& c : a) c = -c;
  return static_cast<int>(z);
}

}  // namespace

RootCounts count_roots_fraction_free(const Polynomial& p) {
  if (p.is_zero()) zero_polynomial();
  // Scale by the lcm of the denominators: a positive integer, the roots unchanged.
  Z lcm = 1;
  for (const Q& c : p.coefficients()) mpz_lcm(lcm.get_mpz_t(), lcm.get_mpz_t(), c.get_den_mpz_t());
  Poly<Z> a(p.coefficients().size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    const Q& c = p.coefficients()[k];
    mpz_divexact(a[k].get_mpz_t(), lcm.get_mpz_t(), c.get_den_mpz_t());
    a[k] *= c.get_num();
  }
  const int zeros = strip_zero_roots(a);
  IntegerRing::normalise(a);
  RootCounts r;
  if (a.size() == 1 || !routh_fraction_free_regular(a, r)) r = count_nonzero_roots<IntegerRing>(a);
  r.axis += zeros;
  return r;
}

RootCounts count_roots_rational(const Polynomial& p) {
  if (p.is_zero()) zero_polynomial();
  Poly<Q> a(p.coefficients().begin(), p.coefficients().end());
  const int zeros = strip_zero_roots(a);
  RootCounts r = count_nonzero_roots<RationalField>(a);
  r.axis += zeros;
  return r;
}

}  // namespace stabgeom::geom
