// The vertical gyro of source B (Galkin and Kuzin): the error dynamics of the radial and
// the integral correction, simulated (Boost.Odeint), and the article's response formulas
// checked symbolically (GiNaC).
//
// Radial correction (1)-(5): p theta0 = K [g (theta - theta0) + A + dA] + dw, an
// integrator in a loop: the error e = theta0 - theta obeys e' = -g K e + K dA + dw, one
// real root -g K.
// Integral correction (7)-(13): the correction rate v passes through Kc / (p + Kd):
//   e' = v + dw,   v' = -Kd v + Kc (-g e + dA),
// so e'' + Kd e' + g Kc e = Kc dA + Kd dw (for constant dw, dA switched on at t = 0 from
// rest): characteristic polynomial p^2 + Kd p + omega0^2 with omega0^2 = g Kc.
// SI units throughout: angles in rad, K in (rad/s) / (m/s^2), Kc in 1/m, Kd in 1/s.
#pragma once

#include <string>
#include <vector>

namespace stabgeom::aero {

struct IntegralGyro {
  double g = 9.80665;   // m/s^2
  double kc = 0;        // 1/m
  double kd = 0;        // 1/s
  double delta_a = 0;   // accelerometer bias, m/s^2
  double delta_w = 0;   // gyro drift, rad/s
};

// The error angle e(t) at the given times, from rest at t = 0: Boost.Odeint's
// Dormand-Prince 5(4) with absolute and relative tolerance 1e-12. Times ascending, >= 0.
std::vector<double> simulate_integral(const IntegralGyro& gyro, const std::vector<double>& times);

// The radial correction's error from e(0) = e0 with no bias: explicit solution of the
// linear ODE by the same integrator.
std::vector<double> simulate_radial(double g_k, double e0, const std::vector<double>& times);

// The article's formulas (12) and (13) and the corrected (13), with Kd = 0, checked
// symbolically: each must solve e'' + omega0^2 e = Kc dA (12) or e'' + omega0^2 e = 0 with
// e'(0) = dw (13: the drift enters through e' = v + dw), and e(0) = 0.
struct ResponseCheck {
  enum class Formula { accelerometer_12, drift_13_printed, drift_13_corrected };
  Formula formula;
  std::string name;
  bool solves_ode = false;        // the residual simplifies to 0
  bool initial_value = false;     // e(0) = 0
  bool initial_slope = false;     // e'(0) as the model requires (0 for (12), dw for (13))
  std::string slope;              // e'(0) of the formula
};
// Computed once, under a lock (GiNaC is not thread-safe).
const std::vector<ResponseCheck>& integral_response_checks();

}  // namespace stabgeom::aero
