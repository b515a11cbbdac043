#include <catch2/catch.hpp>

#include <random>

#include "geom/error.hpp"
#include "geom/polynomial.hpp"
#include "tests/support/seed.hpp"

using stabgeom::Q;
using stabgeom::geom::Polynomial;

TEST_CASE("polynomials drop leading zero coefficients", "[geom][polynomial]") {
  Polynomial p({Q(1), Q(2), Q(0), Q(0)});
  CHECK(p.degree() == 1);
  CHECK(p.leading() == 2);
  CHECK(Polynomial({Q(0), Q(0)}).is_zero());
  CHECK(Polynomial().degree() == -1);
}

TEST_CASE("polynomial arithmetic is exact", "[geom][polynomial]") {
  Polynomial a({Q(1), Q(1)});          // 1 + s
  Polynomial b({Q(-1, 3), Q(0), Q(2)}); // -1/3 + 2 s^2
  Polynomial ab = a * b;
  CHECK(ab == Polynomial({Q(-1, 3), Q(-1, 3), Q(2), Q(2)}));
  CHECK((ab - ab).is_zero());
  CHECK(ab.evaluate(Q(1, 2)) == a.evaluate(Q(1, 2)) * b.evaluate(Q(1, 2)));
  CHECK(ab.derivative() == Polynomial({Q(-1, 3), Q(4), Q(6)}));
  CHECK(ab.reflected() == Polynomial({Q(-1, 3), Q(1, 3), Q(2), Q(-2)}));
  CHECK(stabgeom::geom::to_string(ab) == "-1/3 - 1/3*s + 2*s^2 + 2*s^3");
}

TEST_CASE("evaluate and sign_at agree with Horner's rule in rationals", "[geom][polynomial][random]") {
  // evaluate() runs Horner's rule in integers over a common denominator; the reference
  // runs it in GMP's rationals. Integer and fractional coefficients and points, zero
  // coefficients, signs, degrees 0 to 12, and numbers of up to 80 bits.
  std::mt19937_64 rng(stabgeom::test::seed());
  auto number = [&](bool integer) {
    std::uniform_int_distribution<int> bits(0, 80), coin(0, 3);
    const int b = bits(rng);
    stabgeom::Z n = 0;
    for (int i = 0; i < b; ++i) n = 2 * n + static_cast<int>(rng() & 1);
    if (coin(rng) == 0) n = -n;
    if (integer || coin(rng) == 0) return Q(n);
    stabgeom::Z d = 0;
    while (d == 0) d = stabgeom::Z(static_cast<unsigned long>(rng() % (1ul << (rng() % 40 + 1))));
    Q q(n, d);
    q.canonicalize();
    return q;
  };
  auto horner = [](const Polynomial& p, const Q& s) {
    Q acc = 0;
    for (int k = p.degree(); k >= 0; --k) acc = acc * s + p[k];
    return acc;
  };
  CHECK(Polynomial().evaluate(Q(3, 7)) == 0);
  CHECK(Polynomial().sign_at(Q(3, 7)) == 0);
  for (int i = 0; i < stabgeom::test::scaled(2000, 200); ++i) {
    const int degree = static_cast<int>(rng() % 13);
    const bool integer_coefficients = rng() % 2 == 0, integer_point = rng() % 3 == 0;
    std::vector<Q> c;
    for (int k = 0; k <= degree; ++k) c.push_back(rng() % 4 == 0 ? Q(0) : number(integer_coefficients));
    const Polynomial p(c);
    const Q s = rng() % 8 == 0 ? Q(0) : number(integer_point);
    const Q value = p.evaluate(s);
    INFO("p = " << stabgeom::geom::to_string(p) << ", s = " << s);
    CHECK(value == horner(p, s));
    CHECK(p.sign_at(s) == sgn(value));
    // Canonical, as every Q must be: lowest terms, positive denominator.
    Q copy = value;
    copy.canonicalize();
    CHECK(mpq_equal(copy.get_mpq_t(), value.get_mpq_t()) != 0);
  }
}

TEST_CASE("parse_polynomial names the coefficient that is malformed", "[geom][polynomial][errors]") {
  std::vector<std::string> c{"1", "2", "x3"};
  try {
    stabgeom::geom::parse_polynomial(c, "hurwitz coefficient");
    FAIL("no error");
  } catch (const stabgeom::Error& e) {
    CHECK(e.id() == "bad-number");
    CHECK(e.place() == "hurwitz coefficient c2");
  }
}
