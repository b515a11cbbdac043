// The roll channel: the closed loop of (1.1), the printed (1.9), the example's constants
// and the adaptation algorithm at the example point, against values derived by hand.
#include <catch2/catch.hpp>

#include "aero/roll_channel.hpp"

namespace aero = stabgeom::aero;
using stabgeom::fraction;
using stabgeom::Q;

TEST_CASE("GiNaC derives (1.9), (1.6) and (1.8) from (1.1)-(1.3)", "[aero][roll]") {
  const auto& ids = aero::roll_identities();
  REQUIRE(ids.size() == 7);
  for (const auto& id : ids) {
    INFO(id.name << ": " << id.derived << " vs " << id.printed);
    CHECK(id.identical);
  }
  CHECK(&ids == &aero::roll_identities());  // computed once
}

TEST_CASE("the closed loop of (1.1) by polynomial arithmetic", "[aero][roll]") {
  // Mw = 2, Md = 6, kg = 1, kw = 3, T1 = 1/2, T2 = 1/4: (s/2 + 1)(s/4 + 1) = s^2/8 + 3 s/4 + 1,
  // times (s + 2): s^3/8 + s^2 + 5 s/2 + 2, times s, plus 6 (3 s + 1):
  // s^4/8 + s^3 + 5 s^2/2 + 20 s + 6; over Mw = 2: 3 + 10 s + 5/4 s^2 + 1/2 s^3 + 1/16 s^4.
  const auto a = aero::closed_loop({Q(2), Q(6)}, Q(1), Q(3), fraction(1, 2), fraction(1, 4));
  CHECK(a == std::vector<Q>{Q(3), Q(10), fraction(5, 4), fraction(1, 2), fraction(1, 16)});
}

TEST_CASE("the closed loop equals (1.9) at physical points", "[aero][roll]") {
  const auto il96 = aero::il96();
  for (const auto& [rho, v, j] : {std::tuple{Q(1), Q(100), Q(1000000)}, std::tuple{fraction(31, 100), Q(240), Q(20000000)}}) {
    const auto c = aero::aerodynamic_coefficients(il96, rho, v, j);
    CHECK(aero::closed_loop(c, Q(5), Q(7), fraction(1, 10), fraction(1, 20)) ==
          aero::printed_coefficients(il96, rho, v, j, Q(5), Q(7), fraction(1, 10), fraction(1, 20)));
  }
}

TEST_CASE("the example's constants, exactly", "[aero][roll]") {
  const auto k = aero::example_constants(aero::il96());
  // B0 = (340.3 / 57.7)(0.2358 / 0.4080) = 3403 * 2358 / (577 * 4080) = 8024274 / 2354160.
  CHECK(k.b0_printed_formula == Q(8024274) / Q(2354160));
  CHECK(k.b0_from_1_9 == 2 * k.b0_printed_formula);
  // 1.225 * 340.3 / 4 = 104.216875.
  CHECK(k.divisor_from_3_2 == fraction(104216875, 1000000));
  // B1 = 20e6 / (104.2 * 0.408 * 350 * 57.7^2) = 0.40372...
  CHECK(stabgeom::to_double(k.b1_printed_formula) == Approx(0.403722).epsilon(1e-5));
}

TEST_CASE("the adaptation algorithm at the example point", "[aero][roll]") {
  // M = 0.79, h = 10/12, jx = 1, T1 = T2 = 0.1: Y = 1 - 1.77 (5/6) + 0.83 (25/36) = 0.1013889,
  // T_omega = 0.4 / 0.79 / Y = 4.99391; C2 = 5.19391, C3 = 0.2 T_omega + 0.01 = 1.00878,
  // C4 = 0.01 T_omega = 0.0499391; omega = 0.44 C2 / C3 = 2.26543;
  // k_gamma = 0.14 C2 omega^2 / ((1 - 0.14 * 5/6) 0.79) = 5.34780;
  // k_omega = (2 omega (C2 - 4 C4 omega^2) - 1) / (3.41 (1 - 0.4 * 5/6) 0.79) = 9.96032.
  const aero::FlightPoint f{fraction(79, 100), fraction(5, 6), Q(1), fraction(1, 10), fraction(1, 10)};
  const auto g = aero::adaptation_gains(f);
  CHECK(stabgeom::to_double(g.t_omega) == Approx(4.99391).epsilon(1e-5));
  CHECK(stabgeom::to_double(g.omega) == Approx(2.26543).epsilon(1e-5));
  CHECK(stabgeom::to_double(g.k_gamma) == Approx(5.34780).epsilon(1e-5));
  CHECK(stabgeom::to_double(g.k_omega) == Approx(9.96032).epsilon(1e-5));
  // With 0.14 in (4.8): the denominator is 3.41 (1 - 0.14 * 5/6) 0.79 instead.
  aero::AdaptationOptions o;
  o.kw_altitude = fraction(14, 100);
  CHECK(aero::adaptation_gains(f, o).k_omega * (1 - fraction(14, 100) * f.h) == g.k_omega * (1 - fraction(2, 5) * f.h));
  // The reduced plant's a0 = 3.41 (1 - 0.14 h) M k_gamma = 3.41 * 0.14 C2 omega^2.
  const auto a = aero::reduced_model(f, g.k_gamma, g.k_omega);
  CHECK(a[0] == fraction(341, 100) * fraction(14, 100) * g.c2 * g.omega * g.omega);
  CHECK(a[2] == g.c2);
  CHECK(a[3] == g.c3);
  CHECK(a[4] == g.c4);
}

TEST_CASE("the physical plant at sea level uses the standard atmosphere", "[aero][roll]") {
  // h = 0, M = 1/2: V = 340.294 / 2, rho = 1.225; T_omega = 4 J / (m_omega S l^2 rho V)
  // = 4 * 2e7 / (0.408 * 350 * 3329.29 * 1.225 * 170.147) = 0.807328 s (bc -l).
  const aero::FlightPoint f{fraction(1, 2), Q(0), Q(1), fraction(1, 10), fraction(1, 20)};
  const auto a = aero::physical_model(aero::il96(), f, Q(0), Q(0));
  const double tw = stabgeom::to_double(a[4]) / (0.1 * 0.05);
  CHECK(tw == Approx(0.807328).epsilon(1e-5));
  CHECK(a[0] == 0);
  CHECK(a[1] == 1);
}
