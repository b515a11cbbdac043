#include <catch2/catch.hpp>

#include <random>
#include <utility>

#include "geom/error.hpp"
#include "geom/hurwitz.hpp"
#include "tests/support/polynomials.hpp"
#include "tests/support/seed.hpp"

using stabgeom::Q;
using stabgeom::geom::CertifiedCounts;
using stabgeom::geom::Polynomial;
using stabgeom::geom::RootCounts;
namespace geom = stabgeom::geom;
using stabgeom::test::poly;

namespace {

Polynomial power(const Polynomial& p, int k) {
  Polynomial r = poly({Q(1)});
  for (int i = 0; i < k; ++i) r = r * p;
  return r;
}
const Polynomial s_ = poly({Q(0), Q(1)});

// c * p(lambda s): the same roots divided by lambda, so the same half-planes.
Polynomial rescaled(const Polynomial& p, const Q& c, const Q& lambda) {
  std::vector<Q> a(p.coefficients().begin(), p.coefficients().end());
  Q pw = c;
  for (Q& x : a) {
    x *= pw;
    pw *= lambda;
  }
  return Polynomial(std::move(a));
}

std::string show(const RootCounts& r) {
  return "{rhp " + std::to_string(r.rhp) + ", axis " + std::to_string(r.axis) + ", lhp " +
         std::to_string(r.lhp) + "}";
}

// Every exact-capable test must give `expected`.
void check_exact(const Polynomial& p, RootCounts expected) {
  INFO("P(s) = " << geom::to_string(p) << ", expected " << show(expected));
  const RootCounts ff = geom::count_roots_fraction_free(p);
  const RootCounts ra = geom::count_roots_rational(p);
  const CertifiedCounts ce = geom::count_roots_certified(p);
  INFO("fraction-free " << show(ff) << ", rational " << show(ra) << ", certified "
                        << show(ce.counts));
  CHECK(ff == expected);
  CHECK(ra == expected);
  CHECK(ce.counts == expected);
  CHECK(geom::is_hurwitz_certified(p, geom::IntervalView(p)).hurwitz == expected.is_hurwitz());
  CHECK(geom::is_hurwitz(p) == expected.is_hurwitz());
}

// Random rationals p/q with p in [lo, hi], q in [1, 16].
struct Gen {
  std::mt19937_64 rng;
  explicit Gen(std::uint64_t seed) : rng(seed) {}
  int uniform(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); }
  Q positive() { return stabgeom::fraction(uniform(1, 64), uniform(1, 16)); }
  bool coin() { return uniform(0, 1) == 1; }
};

// A product of random real and complex-pair factors, from `p` up to `degree`, each factor
// put in the right half-plane where `right()` says so (drawn before the factor's kind);
// `expected` gets the root counts by construction.
template <class Right>
Polynomial random_product(Gen& g, Polynomial p, int degree, Right right, int im_divisor, RootCounts& expected) {
  while (p.degree() < degree) {
    const bool r = right();
    if (degree - p.degree() >= 2 && g.coin()) {
      // s^2 - 2 re s + (re^2 + im^2), roots re ± j im
      const Q re = Q(g.positive() / 8) * (r ? 1 : -1);
      const Q im = g.positive() / im_divisor;
      p = p * poly({re * re + im * im, -2 * re, Q(1)});
      (r ? expected.rhp : expected.lhp) += 2;
    } else {
      const Q x = Q(g.positive() / 8) * (r ? 1 : -1);
      p = p * poly({-x, Q(1)});
      (r ? expected.rhp : expected.lhp) += 1;
    }
  }
  return p;
}

}  // namespace

namespace Catch {
template <>
struct StringMaker<RootCounts> {
  static std::string convert(const RootCounts& r) { return show(r); }
};
}  // namespace Catch

TEST_CASE("every test counts the roots of (s+1)^n and (s-1)^n", "[geom][hurwitz]") {
  for (int n = 1; n <= 30; ++n) {
    check_exact(power(poly({Q(1), Q(1)}), n), {0, 0, n});
    check_exact(power(poly({Q(-1), Q(1)}), n), {n, 0, 0});
    const auto d = power(poly({Q(1), Q(1)}), n).to_doubles();
    if (n <= 12) CHECK(geom::count_roots_floating(d) == RootCounts{0, 0, n});
    if (n <= 12) CHECK(geom::count_roots_eigen(d) == RootCounts{0, 0, n});
  }
}

TEST_CASE("the exact tests count roots on the imaginary axis with multiplicity",
          "[geom][hurwitz]") {
  const Polynomial w1 = poly({Q(1), Q(0), Q(1)});   // s^2 + 1
  const Polynomial w2 = poly({Q(4), Q(0), Q(1)});   // s^2 + 4
  const Polynomial l1 = poly({Q(1), Q(1)});         // s + 1
  const Polynomial r2 = poly({Q(-2), Q(1)});        // s - 2
  check_exact(w1, {0, 2, 0});
  check_exact(w1 * w2, {0, 4, 0});
  check_exact(power(w1, 2), {0, 4, 0});
  check_exact(power(w1, 3) * power(r2, 2) * l1, {2, 6, 1});
  check_exact(power(w1, 2) * power(w2, 3) * power(l1, 3), {0, 10, 3});
  check_exact(s_, {0, 1, 0});
  check_exact(power(s_, 3) * poly({Q(2), Q(1)}), {0, 3, 1});
  check_exact(power(s_, 2) * w1 * r2, {1, 4, 0});
  check_exact(poly({Q(7)}), {0, 0, 0});
}

TEST_CASE("the exact tests handle a zero in the first Routh column", "[geom][hurwitz]") {
  // s^4 + s^3 + 2s^2 + 2s + 3: the s^2 row starts with 0 (not all zero); two roots right.
  check_exact(poly({Q(3), Q(2), Q(2), Q(1), Q(1)}), {2, 0, 2});
  // s^5 + 2s^4 + 2s^3 + 4s^2 + 11s + 10: zero pivot in the s^3 row; two roots right.
  check_exact(poly({Q(10), Q(11), Q(4), Q(2), Q(2), Q(1)}), {2, 0, 3});
  // s^5 + s^4 + 2 s^3 + 2 s^2 + s + 1 = (s + 1)(s^2 + 1)^2: zero row, repeated axis roots.
  check_exact(poly({Q(1), Q(1), Q(2), Q(2), Q(1), Q(1)}), {0, 4, 1});
}

TEST_CASE("the exact tests handle an all-zero Routh row", "[geom][hurwitz]") {
  // s^5 + 7s^4 + 6s^3 + 42s^2 + 8s + 56 = (s + 7)(s^2 + 2)(s^2 + 4).
  check_exact(poly({Q(56), Q(8), Q(42), Q(6), Q(7), Q(1)}), {0, 4, 1});
  // Roots symmetric about the origin off the axis: (s^2 - 1)(s + 3) and (s^4 + 1)(s + 1).
  check_exact(poly({Q(-1), Q(0), Q(1)}) * poly({Q(3), Q(1)}), {1, 0, 2});
  check_exact(poly({Q(1), Q(0), Q(0), Q(0), Q(1)}) * poly({Q(1), Q(1)}), {2, 0, 3});
  // s^4 - 1: one root each side, two on the axis.
  check_exact(poly({Q(-1), Q(0), Q(0), Q(0), Q(1)}), {1, 2, 1});
  // (s^2 + 1)(s^2 - 2s + 5)(s^2 + 2s + 5): an axis pair and a quadruple symmetric about 0.
  check_exact(poly({Q(1), Q(0), Q(1)}) * poly({Q(5), Q(-2), Q(1)}) * poly({Q(5), Q(2), Q(1)}),
              {2, 2, 2});
}

TEST_CASE("the strip stage decides tables broken by roots symmetric about the axis",
          "[geom][hurwitz]") {
  // r and -conj(r) off the axis put an exact zero (or a zero row) in the Routh table; P
  // shifted by +d and -d has regular tables that count alike, so no exact test is needed.
  const Polynomial shifted_pair = poly({Q(-1), Q(0), Q(1)}) * poly({Q(3), Q(1)});  // (s^2 - 1)(s + 3)
  const Polynomial quadruple = poly({Q(5), Q(-2), Q(1)}) * poly({Q(5), Q(2), Q(1)}) * poly({Q(2), Q(1)});
  for (const auto& [p, expected] : {std::pair{shifted_pair, RootCounts{1, 0, 2}},
                                    std::pair{quadruple, RootCounts{2, 0, 3}}}) {
    INFO("P(s) = " << geom::to_string(p));
    const auto c = geom::count_roots_certified(p);
    CHECK(c.counts == expected);
    CHECK_FALSE(c.exact_fallback);
    const auto v = geom::is_hurwitz_certified(p, geom::IntervalView(p));
    CHECK_FALSE(v.hurwitz);
    CHECK_FALSE(v.exact_fallback);
  }
  // Roots on the axis stay in the strip for every d: only the exact test counts them.
  const Polynomial axis = poly({Q(1), Q(0), Q(1)}) * poly({Q(1), Q(1)});
  const auto c = geom::count_roots_certified(axis);
  CHECK(c.counts == RootCounts{0, 2, 1});
  CHECK(c.exact_fallback);
  // The yes/no question needs no count: s^3 + s^2 + s + 1's table has a certain exact zero.
  const auto v = geom::is_hurwitz_certified(axis, geom::IntervalView(axis));
  CHECK_FALSE(v.hurwitz);
  CHECK_FALSE(v.exact_fallback);
}

TEST_CASE("negative leading coefficients and leading zeros change nothing", "[geom][hurwitz]") {
  check_exact(poly({Q(-6), Q(-11), Q(-6), Q(-1)}), {0, 0, 3});
  check_exact(poly({Q(6), Q(11), Q(6), Q(1), Q(0), Q(0)}), {0, 0, 3});
  CHECK(geom::count_roots_floating(std::vector<double>{-6, -11, -6, -1, 0}) == RootCounts{0, 0, 3});
  CHECK(geom::count_roots_eigen(std::vector<double>{-6, -11, -6, -1, 0}) == RootCounts{0, 0, 3});
}

TEST_CASE("the zero polynomial has no root count", "[geom][hurwitz][errors]") {
  CHECK_THROWS_AS(geom::count_roots_fraction_free(Polynomial()), stabgeom::Error);
  CHECK_THROWS_AS(geom::count_roots_rational(Polynomial()), stabgeom::Error);
  CHECK_THROWS_AS(geom::count_roots_certified(Polynomial()), stabgeom::Error);
  CHECK_THROWS_AS(geom::count_roots_floating(std::vector<double>{0, 0}), stabgeom::Error);
  CHECK_THROWS_AS(geom::count_roots_eigen(std::vector<double>{}), stabgeom::Error);
  CHECK_THROWS_WITH(geom::count_roots_floating(std::vector<double>(200, 1.0)),
                    Catch::Contains("[degree-too-large]"));
}

TEST_CASE("the exact tests survive huge and tiny coefficients", "[geom][hurwitz]") {
  const Q e40 = stabgeom::parse_rational("1e40", "test");
  const Q em40 = stabgeom::parse_rational("1e-40", "test");
  const Polynomial base = power(poly({Q(1), Q(1)}), 3) * poly({Q(1), Q(-1), Q(1)}) *
                          poly({Q(2), Q(0), Q(1)});  // {2, 2, 3}
  for (const Q& c : {e40, em40, Q(1)})
    for (const Q& lambda : {e40, em40, Q(1)}) check_exact(rescaled(base, c, lambda), {2, 2, 3});
  // Coefficients beyond the double range: the certified test must go exact at low degree
  // (the MPFI stage starts at degree 24, where it decides instead).
  const Polynomial tiny = poly({stabgeom::parse_rational("1e-400", "test"), Q(1)}) * poly({Q(1), Q(1)});
  check_exact(tiny, {0, 0, 2});
  CHECK_FALSE(geom::IntervalView(tiny).usable);
  CHECK(geom::count_roots_certified(tiny).exact_fallback);
  const Polynomial tiny24 = poly({stabgeom::parse_rational("1e-400", "test"), Q(1)}) * power(poly({Q(1), Q(1)}), 23);
  const auto c24 = geom::count_roots_certified(tiny24);
  CHECK(c24.counts == RootCounts{0, 0, 24});
  CHECK_FALSE(c24.exact_fallback);
}

TEST_CASE("the exact tests handle degree 40", "[geom][hurwitz]") {
  const Polynomial p = power(poly({Q(1), Q(1)}), 20) * power(poly({Q(-1, 2), Q(1)}), 10) *
                       power(poly({Q(1), Q(1), Q(1)}), 5);
  REQUIRE(p.degree() == 40);
  check_exact(p, {10, 0, 30});
  check_exact(p * power(poly({Q(3), Q(0), Q(1)}), 3), {10, 6, 30});
}

TEST_CASE("plain floating Routh is wrong where the certified test is right", "[geom][hurwitz]") {
  // (s + 1)(s^2 ± eps s + 1): eps is below double precision, so the floating test sees
  // (almost) the coefficients of (s + 1)(s^2 + 1) for both and cannot get both right.
  const Q eps = stabgeom::parse_rational("1e-20", "test");
  const Polynomial stable = poly({Q(1), Q(1)}) * poly({Q(1), eps, Q(1)});
  const Polynomial unstable = poly({Q(1), Q(1)}) * poly({Q(1), -eps, Q(1)});
  check_exact(stable, {0, 0, 3});
  check_exact(unstable, {2, 0, 1});
  const RootCounts fs = geom::count_roots_floating(stable.to_doubles());
  const RootCounts fu = geom::count_roots_floating(unstable.to_doubles());
  CHECK((fs != RootCounts{0, 0, 3} || fu != RootCounts{2, 0, 1}));
  CHECK(geom::count_roots_certified(stable).exact_fallback);
  // From degree 24 on, MPFI at 212 bits tells them apart; below its precision (eps =
  // 10^-80) only the exact test does.
  const Polynomial rest = power(poly({Q(1), Q(1)}), 22);
  const Q tinier = stabgeom::parse_rational("1e-80", "test");
  for (const auto& [e, fallback] : {std::pair{eps, false}, std::pair{tinier, true}}) {
    INFO("eps = " << e.get_d());
    const auto cs = geom::count_roots_certified(rest * poly({Q(1), e, Q(1)}));
    const auto cu = geom::count_roots_certified(rest * poly({Q(1), Q(-e), Q(1)}));
    CHECK(cs.counts == RootCounts{0, 0, 24});
    CHECK(cu.counts == RootCounts{2, 0, 22});
    CHECK(cs.exact_fallback == fallback);
    CHECK(cu.exact_fallback == fallback);
  }
  // A coefficient below the double range: floating sees a root at zero.
  const Polynomial tiny = poly({stabgeom::parse_rational("1e-400", "test"), Q(1)}) * poly({Q(1), Q(1)});
  CHECK(geom::count_roots_floating(tiny.to_doubles()) != RootCounts{0, 0, 2});
}

TEST_CASE("all tests agree on random polynomials straddling the stability boundary",
          "[geom][hurwitz][random]") {
  // Products of random real and complex-pair factors; each factor is put on either side of
  // the imaginary axis at random, so the counts are known by construction and the family
  // crosses the boundary in every direction. 10^5 polynomials of degree 1..12.
  Gen g(stabgeom::test::seed());
  int fallbacks = 0;
  const int count = stabgeom::test::scaled(100000, 5000);
  for (int iter = 0; iter < count; ++iter) {
    const int degree = g.uniform(1, 12);
    RootCounts expected;
    const Q lead = g.positive();
    const Polynomial p = random_product(g, poly({lead}), degree, [&] { return g.coin(); }, 4, expected);
    INFO("iteration " << iter << ": P(s) = " << geom::to_string(p) << ", expected " << show(expected));
    const auto ce = geom::count_roots_certified(p);
    fallbacks += ce.exact_fallback;
    const auto d = p.to_doubles();
    // REQUIRE-style single check keeps 10^5 iterations' output small on success.
    const bool all_agree = geom::is_hurwitz(p) == expected.is_hurwitz() &&
                           geom::count_roots_fraction_free(p) == expected &&
                           geom::count_roots_rational(p) == expected && ce.counts == expected &&
                           geom::count_roots_floating(d) == expected &&
                           geom::count_roots_eigen(d) == expected;
    if (!all_agree) {
      CHECK(show(geom::count_roots_fraction_free(p)) == show(expected));
      CHECK(show(geom::count_roots_rational(p)) == show(expected));
      CHECK(show(ce.counts) == show(expected));
      CHECK(show(geom::count_roots_floating(d)) == show(expected));
      CHECK(show(geom::count_roots_eigen(d)) == show(expected));
      FAIL("disagreement");
    }
  }
  // The filter must do its job: on well-separated roots it rarely needs the exact test.
  CHECK(fallbacks < count / 100);
}

TEST_CASE("the certified test agrees with the exact one on random near-degenerate polynomials",
          "[geom][hurwitz][random]") {
  // Axis factors (s^2 + c), roots at zero and tiny real parts: where intervals cannot
  // decide, the certified test must fall back, never guess.
  Gen g(stabgeom::test::seed() + 1);
  const Q tiny = stabgeom::parse_rational("1e-25", "test");
  for (int iter = 0; iter < 20000; ++iter) {
    const int degree = g.uniform(1, 10);
    Polynomial p = poly({g.positive()});
    RootCounts expected;
    while (p.degree() < degree) {
      const int kind = g.uniform(0, 3);
      if (kind == 0 && degree - p.degree() >= 2) {
        p = p * poly({g.positive(), Q(0), Q(1)});
        expected.axis += 2;
      } else if (kind == 1) {
        p = p * s_;
        expected.axis += 1;
      } else if (kind == 2 && degree - p.degree() >= 2) {
        const bool right = g.coin();
        p = p * poly({g.positive(), right ? Q(-tiny) : tiny, Q(1)});
        (right ? expected.rhp : expected.lhp) += 2;
      } else {
        const bool right = g.coin();
        p = p * poly({g.positive() * (right ? -1 : 1), Q(1)});
        (right ? expected.rhp : expected.lhp) += 1;
      }
    }
    INFO("iteration " << iter << ": P(s) = " << geom::to_string(p) << ", expected " << show(expected));
    const bool ok = geom::count_roots_certified(p).counts == expected &&
                    geom::is_hurwitz(p) == expected.is_hurwitz() &&
                    geom::count_roots_fraction_free(p) == expected &&
                    geom::count_roots_rational(p) == expected;
    if (!ok) check_exact(p, expected);
    REQUIRE(ok);
  }
}

TEST_CASE("the exact tests agree with Eigen on random integer polynomials", "[geom][hurwitz][random]") {
  // No construction here: dense random coefficients, where the interval filter and the
  // exact chains take arbitrary paths. Eigen decides only where its roots are clear.
  Gen g(stabgeom::test::seed() + 2);
  int compared = 0;
  for (int iter = 0; iter < 20000; ++iter) {
    const int degree = g.uniform(1, 10);
    std::vector<Q> c;
    for (int k = 0; k <= degree; ++k) c.push_back(Q(g.uniform(-3, 6)));
    c.back() = Q(g.uniform(1, 4));
    const Polynomial p(std::move(c));
    const RootCounts ff = geom::count_roots_fraction_free(p);
    INFO("iteration " << iter << ": P(s) = " << geom::to_string(p));
    REQUIRE(ff.degree() == p.degree());
    REQUIRE(geom::count_roots_rational(p) == ff);
    REQUIRE(geom::count_roots_certified(p).counts == ff);
    if (ff.axis == 0) {
      // Exact says no axis root: Eigen agrees unless a root is within its tolerance.
      const RootCounts ei = geom::count_roots_eigen(p.to_doubles());
      if (ei.axis == 0) {
        REQUIRE(ei == ff);
        ++compared;
      }
    }
  }
  CHECK(compared > 15000);
}

TEST_CASE("sector stability decides the oscillation degree of known roots exactly", "[geom][hurwitz][sector]") {
  using stabgeom::fraction;
  // (s + 1)^2 + 4 = s^2 + 2 s + 5: roots -1 +- 2j, oscillation degree |Im| / |Re| = 2.
  const Polynomial p({Q(5), Q(2), Q(1)});
  CHECK(geom::is_sector_stable(p, fraction(201, 100)));
  CHECK_FALSE(geom::is_sector_stable(p, fraction(199, 100)));
  // On the sector's edge (mu = 2) the roots are on its boundary: not inside.
  CHECK_FALSE(geom::is_sector_stable(p, Q(2)));
  // Real roots (s + 1)(s + 3) are inside every sector; an unstable polynomial in none.
  CHECK(geom::is_sector_stable(Polynomial({Q(3), Q(4), Q(1)}), fraction(1, 1000)));
  CHECK_FALSE(geom::is_sector_stable(Polynomial({Q(-3), Q(2), Q(1)}), Q(1000)));
  // (s + 1)(s^2 + s + 1): roots -1 and -1/2 +- j sqrt(3)/2, degree sqrt(3) = 1.7320508...
  const Polynomial q({Q(1), Q(2), Q(2), Q(1)});
  CHECK(geom::is_sector_stable(q, fraction(17321, 10000)));
  CHECK_FALSE(geom::is_sector_stable(q, fraction(17320, 10000)));
  // The sector polynomial has twice the degree (|Q(w)|^2).
  CHECK(geom::sector_polynomial(q, Q(1)).degree() == 6);
}

TEST_CASE("the certified test at degree 20 to 40: right, and rarely exact", "[geom][hurwitz][random]") {
  // Products of random factors on either side of the axis (the benchmark's kind of set):
  // from n = 30 on the double intervals give up on most of them, and the MPFI stage must
  // decide nearly all of those, with the counts known by construction.
  Gen g(stabgeom::test::seed());
  const int per_degree = stabgeom::test::scaled(60, 10);
  for (const int degree : {20, 30, 40}) {
    INFO("degree " << degree);
    int fallbacks = 0;
    for (int iter = 0; iter < per_degree; ++iter) {
      const bool all_left = iter % 2 == 0;
      RootCounts expected;
      const Polynomial p = random_product(
          g, poly({Q(1)}), degree, [&] { return !all_left && g.uniform(0, 2) == 0; }, 8, expected);
      const auto c = geom::count_roots_certified(p);
      fallbacks += c.exact_fallback;
      if (c.counts != expected || geom::count_roots_fraction_free(p) != expected ||
          geom::is_hurwitz(p) != expected.is_hurwitz()) {
        CHECK(show(c.counts) == show(expected));
        FAIL("P(s) = " << geom::to_string(p));
      }
    }
    // The factors come from a small set of rationals, so roots symmetric about the axis
    // recur (an exact zero in the Routh table): the strip stage decides most of those, the
    // exact test the rest.
    if (degree >= 30) CHECK(fallbacks * 10 <= per_degree);  // at most 10 %
  }
}
