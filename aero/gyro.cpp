#include "aero/gyro.hpp"

#include <ginac/ginac.h>

#include <array>
#include <boost/numeric/odeint.hpp>
#include <mutex>
#include <sstream>

namespace stabgeom::aero {
namespace {

namespace odeint = boost::numeric::odeint;

template <class State, class System>
std::vector<double> integrate_at(System system, State x, const std::vector<double>& times) {
  std::vector<double> out;
  auto stepper = odeint::make_controlled(1e-12, 1e-12, odeint::runge_kutta_dopri5<State>());
  if (times.empty()) return out;
  double t = 0;
  for (double target : times) {
    if (target > t) {
      odeint::integrate_adaptive(stepper, system, x, t, target, (target - t) / 16);
      t = target;
    }
    out.push_back(x[0]);
  }
  return out;
}

}  // namespace

std::vector<double> simulate_integral(const IntegralGyro& p, const std::vector<double>& times) {
  using State = std::array<double, 2>;  // e, v
  auto system = [&p](const State& x, State& dx, double) {
    dx[0] = x[1] + p.delta_w;
    dx[1] = -p.kd * x[1] + p.kc * (-p.g * x[0] + p.delta_a);
  };
  return integrate_at(system, State{0, 0}, times);
}

std::vector<double> simulate_radial(double g_k, double e0, const std::vector<double>& times) {
  using State = std::array<double, 1>;
  auto system = [g_k](const State& x, State& dx, double) { dx[0] = -g_k * x[0]; };
  return integrate_at(system, State{e0}, times);
}

const std::vector<ResponseCheck>& integral_response_checks() {
  static std::mutex lock;
  static std::vector<ResponseCheck> result;
  const std::lock_guard<std::mutex> guard(lock);
  if (!result.empty()) return result;
  using namespace GiNaC;
  const symbol t("t"), da("dA"), dw("dw");
  const possymbol g("g"), kc("Kc");
  const ex w0 = sqrt(g * kc);
  auto text = [](const ex& e) {
    std::ostringstream o;
    o << e;
    return o.str();
  };
  using Formula = ResponseCheck::Formula;
  auto check = [&](Formula formula, const std::string& name, const ex& e, const ex& forcing, const ex& slope) {
    ResponseCheck r;
    r.formula = formula;
    r.name = name;
    const ex residual = (e.diff(t, 2) + pow(w0, 2) * e - forcing).expand().normal();
    r.solves_ode = residual.is_zero();
    r.initial_value = e.subs(t == 0).normal().is_zero();
    const ex s0 = e.diff(t).subs(t == 0).normal();
    r.slope = text(s0);
    r.initial_slope = (s0 - slope).normal().is_zero();
    result.push_back(r);
  };
  check(Formula::accelerometer_12, "(12) accelerometer bias", da * kc / pow(w0, 2) * (1 - cos(w0 * t)), kc * da, 0);
  check(Formula::drift_13_printed, "(13) gyro drift, as printed", dw * kc / w0 * sin(w0 * t), 0, dw);
  check(Formula::drift_13_corrected, "(13) gyro drift, corrected: dw / omega0 sin omega0 t", dw / w0 * sin(w0 * t), 0, dw);
  return result;
}

}  // namespace stabgeom::aero
