// Least-squares fits, and what the text's fitted polynomials fit.
#include <catch2/catch.hpp>

#include <cmath>

#include "aero/atmosphere.hpp"
#include "aero/fit.hpp"

namespace aero = stabgeom::aero;

TEST_CASE("polyfit recovers a polynomial from its own values", "[aero][fit]") {
  const auto x = aero::grid(-1, 2, 9);
  std::vector<double> y;
  for (double t : x) y.push_back(3 - 2 * t + 0.5 * t * t);
  const auto p = aero::polyfit(x, y, 2);
  REQUIRE(p.size() == 3);
  CHECK(p[0] == Approx(3).epsilon(1e-12));
  CHECK(p[1] == Approx(-2).epsilon(1e-12));
  CHECK(p[2] == Approx(0.5).epsilon(1e-12));
  CHECK(aero::polyval(p, 1.5) == Approx(3 - 3 + 1.125).epsilon(1e-12));
}

TEST_CASE("polyfit's line through three points is the least-squares line", "[aero][fit]") {
  // (0, 0), (1, 1), (2, 1): slope 1/2, intercept 1/6 (normal equations by hand).
  const auto p = aero::polyfit({0, 1, 2}, {0, 1, 1}, 1);
  CHECK(p[0] == Approx(1.0 / 6).epsilon(1e-12));
  CHECK(p[1] == Approx(0.5).epsilon(1e-12));
}

TEST_CASE("(2.4) is the least-squares quadratic of the standard density at 1-km steps", "[aero][fit]") {
  const auto x = aero::grid(0, 1, 12);
  std::vector<double> y;
  for (double h : x) y.push_back(aero::standard_atmosphere(h * 12000).density / 1.225);
  const auto p = aero::polyfit(x, y, 2);
  CHECK(std::round(p[0] * 1e4) == 9957);
  CHECK(std::round(p[1] * 1e4) == -10912);
  CHECK(std::round(p[2] * 1e4) == 3567);
}
