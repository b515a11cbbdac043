#include <catch2/catch.hpp>

#include "geom/error.hpp"
#include "geom/polynomial.hpp"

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
