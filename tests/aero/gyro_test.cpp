// The vertical gyro's models: the ODE solutions against closed forms, and the symbolic
// checks of the article's response formulas.
#include <catch2/catch.hpp>

#include <cmath>

#include "aero/gyro.hpp"

namespace aero = stabgeom::aero;

TEST_CASE("the radial correction's error decays as exp(-g K t)", "[aero][gyro]") {
  const auto v = aero::simulate_radial(0.5, 2, {0, 1, 4});
  CHECK(v[0] == 2);
  CHECK(v[1] == Approx(2 * std::exp(-0.5)).epsilon(1e-10));
  CHECK(v[2] == Approx(2 * std::exp(-2.0)).epsilon(1e-10));
}

TEST_CASE("the integral correction's error follows (12) and dw / omega0 sin omega0 t", "[aero][gyro]") {
  aero::IntegralGyro g;
  g.kc = 1 / 6.4e6;
  const double w0 = std::sqrt(g.g * g.kc);
  const double quarter = M_PI / 2 / w0;
  aero::IntegralGyro a = g;
  a.delta_a = 0.01;
  // (12) at a quarter period: dA Kc / omega0^2 = dA / g; at half a period twice that.
  const auto ea = aero::simulate_integral(a, {quarter, 2 * quarter});
  CHECK(ea[0] == Approx(0.01 / g.g).epsilon(1e-8));
  CHECK(ea[1] == Approx(0.02 / g.g).epsilon(1e-8));
  aero::IntegralGyro w = g;
  w.delta_w = 1e-4;
  const auto ew = aero::simulate_integral(w, {quarter});
  CHECK(ew[0] == Approx(1e-4 / w0).epsilon(1e-8));
  // Damping: with Kd > 0 the drift's error settles at Kd domega / omega0^2 (e'' + Kd e' +
  // omega0^2 e = Kd domega). Kd = 0.005 > 2 omega0 is overdamped; the slow root is
  // -Kd/2 + sqrt(Kd^2/4 - omega0^2) = -3.3e-4 1/s, so 2e5 s are 66 of its time constants.
  aero::IntegralGyro d = w;
  d.kd = 0.005;
  const auto ed = aero::simulate_integral(d, {2e5});
  CHECK(ed[0] == Approx(0.005 * 1e-4 / (w0 * w0)).epsilon(1e-3));
}

TEST_CASE("GiNaC confirms (12), refutes (13) as printed, confirms the corrected (13)", "[aero][gyro]") {
  const auto& r = aero::integral_response_checks();
  REQUIRE(r.size() == 3);
  CHECK((r[0].solves_ode && r[0].initial_value && r[0].initial_slope));
  CHECK((r[1].solves_ode && r[1].initial_value));
  CHECK_FALSE(r[1].initial_slope);
  CHECK(r[1].slope.find("Kc") != std::string::npos);  // Kc domega
  CHECK((r[2].solves_ode && r[2].initial_value && r[2].initial_slope));
}
