#include <catch2/catch.hpp>

#include "geom/roots.hpp"

using stabgeom::fraction;
using stabgeom::Q;
using stabgeom::geom::Polynomial;
namespace geom = stabgeom::geom;

TEST_CASE("isolate_real_roots finds rational and irrational roots, each once", "[geom][roots]") {
  // (x - 1/3)(x - 1)(x - 2)(x^2 - 2)^2: roots 1/3, 1, sqrt 2 (double), 2, -sqrt 2.
  const Polynomial p = Polynomial({-fraction(1, 3), Q(1)}) * Polynomial({Q(-1), Q(1)}) *
                       Polynomial({Q(-2), Q(1)}) * Polynomial({Q(-2), Q(0), Q(1)}) *
                       Polynomial({Q(-2), Q(0), Q(1)});
  const Q width = fraction(1, 1000);
  const auto roots = geom::isolate_positive_roots(p, width);
  REQUIRE(roots.size() == 4);
  const double expected[] = {1.0 / 3, 1.0, 1.4142135623730951, 2.0};
  for (std::size_t i = 0; i < 4; ++i) {
    INFO("root " << i);
    CHECK(roots[i].second - roots[i].first <= width);
    CHECK(roots[i].first.get_d() <= expected[i] + 1e-12);
    CHECK(roots[i].second.get_d() >= expected[i] - 1e-12);
    if (roots[i].first != roots[i].second) {
      // An isolating interval: a sign change of the square-free part, no root at the ends
      // unless exact.
      CHECK(sgn(p.evaluate(roots[i].second)) != 0);
    }
  }
  const auto all = geom::isolate_real_roots(p, Q(-10), Q(10), width);
  CHECK(all.size() == 5);
  CHECK(geom::isolate_real_roots(p, Q(1), Q(2), width).size() == 1);  // open interval: only sqrt 2
}

TEST_CASE("a polynomial without real roots has none", "[geom][roots]") {
  CHECK(geom::isolate_real_roots(Polynomial({Q(1), Q(0), Q(1)}), Q(-100), Q(100), Q(1)).empty());
  CHECK(geom::isolate_positive_roots(Polynomial({Q(1), Q(1)}), Q(1)).empty());
}
