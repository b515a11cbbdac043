#include <catch2/catch.hpp>

#include <algorithm>
#include <random>
#include <vector>

#include "geom/detail/homogeneous_sign.hpp"
#include "geom/polynomial.hpp"
#include "geom/roots.hpp"
#include "geom/rational.hpp"
#include "tests/support/seed.hpp"

using stabgeom::Q;
using stabgeom::Z;
namespace detail = stabgeom::geom::detail;

namespace {

// The reference: p(a/b) by Horner's rule in GMP's rationals.
int rational_sign(const std::vector<Z>& c, const Z& a, const Z& b) {
  const Q x(a, b);
  Q acc = 0;
  for (auto k = c.size(); k-- > 0;) acc = acc * x + Q(c[k]);
  return sgn(acc);
}

// An integer of up to max_bits random bits, of random sign.
Z random_integer(std::mt19937_64& rng, int max_bits) {
  const int bits = static_cast<int>(rng() % static_cast<unsigned>(max_bits + 1));
  Z n = 0;
  for (int i = 0; i < bits; ++i) n = 2 * n + static_cast<int>(rng() & 1);
  return rng() % 2 == 0 ? Z(-n) : n;
}

}  // namespace

TEST_CASE("the integer signs of p(a/b) agree with rational evaluation, roots included", "[geom][polynomial][random]") {
  // Horner's rule, the balanced split and the dispatch between them, against Horner's rule
  // in rationals: degrees 0 to 90 (across the split's thresholds and its padding to powers
  // of two), coefficients of up to 100 bits with zeros among them, and points a/b with a of
  // up to 300 bits and b = 1, b a power of two (the bisection midpoints CGAL asks about) or
  // b odd. A third of the polynomials get the factor (b x - a), so that the sign at a/b is
  // exactly zero.
  std::mt19937_64 rng(stabgeom::test::seed());
  auto integer = [&](int max_bits) { return random_integer(rng, max_bits); };
  int zeros = 0, split = 0;  // split: where homogeneous_sign takes the balanced split
  for (int i = 0; i < stabgeom::test::scaled(1500, 150); ++i) {
    const int degree = static_cast<int>(rng() % 91);
    std::vector<Z> c;
    for (int k = 0; k <= degree; ++k) c.push_back(rng() % 5 == 0 ? Z(0) : integer(100));
    Z a = integer(rng() % 2 == 0 ? 12 : 300), b;
    switch (rng() % 3) {
      case 0: b = 1; break;
      case 1: mpz_ui_pow_ui(b.get_mpz_t(), 2, rng() % 70 + 1); break;
      default: b = 2 * Z(integer(60) * integer(60)) + 1; b = abs(b); break;
    }
    if (rng() % 3 == 0) {  // times (b x - a)
      std::vector<Z> r(c.size() + 1, Z(0));
      for (std::size_t k = 0; k < c.size(); ++k) {
        r[k + 1] += b * c[k];
        r[k] -= a * c[k];
      }
      c = r;
    }
    while (c.size() > 1 && c.back() == 0) c.pop_back();
    std::vector<mpz_srcptr> p;
    for (const Z& z : c) p.push_back(z.get_mpz_t());
    const int expected = rational_sign(c, a, b);
    INFO("degree " << c.size() - 1 << ", a = " << a << ", b = " << b);
    CHECK(detail::homogeneous_sign_horner(p.data(), p.size(), a.get_mpz_t(), b.get_mpz_t()) == expected);
    CHECK(detail::homogeneous_sign_split(p.data(), p.size(), a.get_mpz_t(), b.get_mpz_t()) == expected);
    CHECK(detail::homogeneous_sign(p.data(), p.size(), a.get_mpz_t(), b.get_mpz_t()) == expected);
    zeros += expected == 0;
    split += p.size() > detail::kSplitDegree &&
             std::max(mpz_sizeinbase(a.get_mpz_t(), 2), mpz_sizeinbase(b.get_mpz_t(), 2)) >= detail::kSplitBits;
  }
  // The cases the loop is there for did occur.
  CHECK(zeros >= stabgeom::test::scaled(300, 20));
  CHECK(split >= stabgeom::test::scaled(50, 3));
  const Z one = 1;
  CHECK(detail::homogeneous_sign_horner(nullptr, 0, one.get_mpz_t(), one.get_mpz_t()) == 0);
  CHECK(detail::homogeneous_sign_split(nullptr, 0, one.get_mpz_t(), one.get_mpz_t()) == 0);
}

TEST_CASE("enclose_root narrows an isolating interval to its root, exactly", "[geom][polynomial][random]") {
  // Integer polynomials of degree 1 to 10 (a third with a rational root 1/3 or -5/2 put in
  // as a factor), their real roots isolated by Sturm sequences (isolate_real_roots), and
  // each isolating interval with nonzero signs at both ends narrowed by 1, 30 and 300 bits.
  // The result must lie in the interval, be as narrow as asked, and hold the root: opposite
  // nonzero signs at its ends and one root inside (Sturm again), or be the root itself.
  std::mt19937_64 rng(stabgeom::test::seed());
  auto integer = [&](int max_bits) { return random_integer(rng, max_bits); };
  int intervals = 0;
  for (int i = 0; i < stabgeom::test::scaled(80, 10); ++i) {
    const int degree = 1 + static_cast<int>(rng() % 10);
    std::vector<Q> c;
    for (int k = 0; k <= degree; ++k) c.push_back(Q(rng() % 4 == 0 ? Z(0) : integer(40)));
    if (c.back() == 0) c.back() = 1;
    stabgeom::geom::Polynomial p(c);
    if (rng() % 3 == 0) p = p * stabgeom::geom::Polynomial(rng() % 2 ? std::vector<Q>{Q(-1), Q(3)} : std::vector<Q>{Q(5), Q(2)});
    std::vector<Z> zc;
    for (const Q& q : p.coefficients()) zc.push_back(q.get_num());
    std::vector<mpz_srcptr> ptrs;
    for (const Z& z : zc) ptrs.push_back(z.get_mpz_t());
    const Q bound = stabgeom::geom::cauchy_bound(p);
    for (const auto& [lo, hi] : stabgeom::geom::isolate_real_roots(p, -bound, bound, Q(1))) {
      if (lo == hi || p.sign_at(lo) == 0 || p.sign_at(hi) == 0) continue;
      for (unsigned long bits : {1ul, 30ul, 300ul}) {
        INFO("p = " << stabgeom::geom::to_string(p) << ", (" << lo << ", " << hi << "), " << bits << " bits");
        const auto r = detail::enclose_root(ptrs.data(), ptrs.size(), lo, hi, p.sign_at(lo), bits);
        CHECK(lo <= r.lo);
        CHECK(r.lo <= r.hi);
        CHECK(r.hi <= hi);
        Q limit = hi - lo;
        mpz_mul_2exp(limit.get_den_mpz_t(), limit.get_den_mpz_t(), bits);
        limit.canonicalize();
        CHECK(r.hi - r.lo <= limit);
        if (r.lo == r.hi) {
          CHECK(p.sign_at(r.lo) == 0);
        } else {
          CHECK(p.sign_at(r.lo) == p.sign_at(lo));
          CHECK(p.sign_at(r.hi) == -p.sign_at(lo));
          CHECK(stabgeom::geom::count_real_roots(p, r.lo, r.hi) == 1);
        }
        ++intervals;
      }
    }
  }
  CHECK(intervals >= stabgeom::test::scaled(150, 15));
  // A guess that lands on a rational root returns it: 2x - 1 on (0, 1), whose secant points
  // at 1/2 exactly.
  const Z minus_one = -1, two = 2;
  const mpz_srcptr line[] = {minus_one.get_mpz_t(), two.get_mpz_t()};
  const auto half = detail::enclose_root(line, 2, Q(0), Q(1), -1, 10);
  CHECK(half.lo == Q(1, 2));
  CHECK(half.hi == Q(1, 2));
}
