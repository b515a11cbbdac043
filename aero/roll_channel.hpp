// The roll channel of source A's appendix: the aircraft, its aerodynamic coefficients, the
// closed-loop characteristic polynomial, the text's reduced model and the adaptation
// algorithm. Everything here is exact over Q; the atmosphere enters through
// standard_atmosphere_q (20 significant digits).
//
// The open loop (1.1):
//   L(s) = Md / (s + Mw) * (kw + kg / s) * 1 / (T1 s + 1) * 1 / (T2 s + 1),
// Md = m_delta q S l / J (1.3), Mw = m_omega q S l / J * l / (2 V) (1.2), q = rho V^2 / 2.
// The closed loop's characteristic polynomial is the numerator of 1 + L(s),
//   s (s + Mw)(T1 s + 1)(T2 s + 1) + Md (kw s + kg),
// divided by Mw so that a1 = 1 at zero gains, as (1.9) writes it.
#pragma once

#include <string>
#include <vector>

#include "geom/polynomial.hpp"

namespace stabgeom::aero {

// The example aircraft (Il-96-300 class), source A, appendix §3, with the signs of the
// two coefficients dropped as the text does.
struct Aircraft {
  Q inertia_max;  // Jx max = 20e6 (printed "kGm^2"; kg m^2 is what B1 = 0.40 needs)
  Q wing_area;    // S = 350 m^2
  Q chord;        // l = 57.7 m
  Q m_omega;      // m_x^omega_x = 0.4080
  Q m_delta;      // m_x^delta = 0.2358
};
Aircraft il96();

// A flight condition in the text's relative variables (2.1)-(2.3), with the actuator time
// constants: M, h = H / 12 km, jx = Jx / Jx max, T1, T2 (s).
struct FlightPoint {
  Q mach, h, jx, t1, t2;
};
inline const Q kHmax = Q(12000);  // H max (2.2), m

// The text's fitted polynomials of the relative altitude h = H / 12 km, once for exact
// rationals and doubles (T = Q or double; the literals are ratios of integers, exact in Q):
//   x_rho (2.4): rho / rho_max = 0.9957 - 1.0912 h + 0.3567 h^2,
//   (2.5) and (3.3): a / 340.3 = 1 - 0.1363 h,
//   Y (3.7), the fit as printed: 0.9884 - 1.7731 h + 0.8306 h^2, and (3.8) rounded:
//   1.00 - 1.77 h + 0.83 h^2.
template <class T>
T density_fit(const T& h) {
  return T(9957) / T(10000) - T(10912) / T(10000) * h + T(3567) / T(10000) * h * h;
}
template <class T>
T sound_fit(const T& h) {
  return T(1) - T(1363) / T(10000) * h;
}
template <class T>
T y_fit(const T& h) {
  return T(9884) / T(10000) - T(17731) / T(10000) * h + T(8306) / T(10000) * h * h;
}
template <class T>
T y_rounded(const T& h) {
  return T(1) - T(177) / T(100) * h + T(83) / T(100) * h * h;
}
inline const Q kRhoMax = fraction(1225, 1000);  // kg/m^3, (2.4)
inline const Q kSoundMax = fraction(3403, 10);  // m/s, (2.5)

// The aerodynamic coefficients (1.2), (1.3) at density rho, airspeed V, inertia J.
struct Aerodynamics {
  Q m_omega_bar;  // Mx^omega_x, 1/s
  Q m_delta_bar;  // Mx^delta, 1/s^2
};
Aerodynamics aerodynamic_coefficients(const Aircraft& a, const Q& rho, const Q& v, const Q& inertia);

// The closed loop of (1.1), multiplied out by polynomial arithmetic and divided by Mw:
// ascending a0..a4. Precondition: Mw != 0.
std::vector<Q> closed_loop(const Aerodynamics& c, const Q& k_gamma, const Q& k_omega, const Q& t1, const Q& t2);

// The printed coefficients (1.9), with T_omega from (1.8) and Md/Mw from (1.6).
std::vector<Q> printed_coefficients(const Aircraft& a, const Q& rho, const Q& v, const Q& inertia, const Q& k_gamma,
                                    const Q& k_omega, const Q& t1, const Q& t2);

// The symbolic derivation with GiNaC: the characteristic polynomial of (1.1) with every
// quantity a symbol, its coefficients, and whether each equals (1.9) identically (after
// substituting (1.2), (1.3) and q = rho V^2 / 2). Also the identities (1.6) and (1.8).
// Computed once, under a lock (GiNaC is not thread-safe).
struct SymbolicIdentity {
  std::string name, derived, printed;
  bool identical = false;
};
const std::vector<SymbolicIdentity>& roll_identities();

// The plant, in the text's reduced model (3.12) with the example's constants:
//   T_omega = B1 jx / M / (1 - 1.77 h + 0.83 h^2)   (3.10) with B1 = 0.40,
//   a0 = B0 (1 - 0.14 h) M kg, a1 = B0 (1 - 0.14 h) M kw + 1, B0 = 3.41,
// and a2..a4 from T_omega, T1, T2.
Q reduced_t_omega(const FlightPoint& f);
std::vector<Q> reduced_model(const FlightPoint& f, const Q& k_gamma, const Q& k_omega);

// The plant built consistently from (1.1)-(1.9): V = M a(H), rho(H) from the standard
// atmosphere at H = 12 km * h, J = jx Jx max, and the closed loop of (1.1).
std::vector<Q> physical_model(const Aircraft& a, const FlightPoint& f, const Q& k_gamma, const Q& k_omega);
// Its aerodynamic coefficients at f (the gains do not enter them): compute once, then
// closed_loop for each pair of gains.
Aerodynamics physical_aerodynamics(const Aircraft& a, const FlightPoint& f);

// The adaptation algorithm (4.3)-(4.8) as printed:
//   T_omega (4.4), C2 = T_omega + T1 + T2, C3 = T_omega T1 + T_omega T2 + T1 T2,
//   C4 = T_omega T1 T2, omega = 0.44 C2 / C3,
//   kg = 0.14 C2 omega^2 / ((1 - 0.14 h) M),
//   kw = (2 omega (C2 - 4 C4 omega^2) - 1) / (3.41 (1 - 0.4 h) M),
// and the corrections of the text's discrepancies, one option each.
struct AdaptationOptions {
  Q kw_altitude = fraction(2, 5);  // the 0.4 of (4.8)'s (1 - 0.4 h); (3.12) and (4.7) have 0.14
  // T_omega by (4.4), with Y of (3.8); false: with (3.6)'s own denominator
  // x_rho(h) (1 - 0.1363 h), which (3.7) replaced by a fit of x_rho(h) (1 - 0.8522 h).
  bool fitted_denominator = true;
  // Both gains times this: 1/2 undoes the factor 2 that B0 of (3.13) lacks against (1.9).
  Q gain_scale = Q(1);
};
struct Gains {
  Q t_omega, c2, c3, c4, omega, k_gamma, k_omega;
};
Gains adaptation_gains(const FlightPoint& f, const AdaptationOptions& o = {});

// T_omega by (3.6) with B1 = 0.40: 0.40 jx / M / (x_rho(h) (1 - 0.1363 h)).
Q unfitted_t_omega(const FlightPoint& f);

// The constants the text computes for the example: B0 by (3.13), B1 by (3.11) with the
// printed 104.2, and the exact values their derivations give (B0 from (1.9) with
// V = 340.3 (1 - 0.1363 h) M, which has a factor 2 that (3.13) drops; 104.2 from
// 4 / (rho max a max) = 4 / (1.225 * 340.3)).
struct ExampleConstants {
  Q b0_printed_formula, b0_from_1_9, b1_printed_formula, b1_from_3_2, divisor_from_3_2;
};
ExampleConstants example_constants(const Aircraft& a);

}  // namespace stabgeom::aero
