// gk23.*: the vertical gyro with radial and with integral correction (source B, Galkin and
// Kuzin): stability, the time constant, the static error, the Schuler period, the response
// formulas (12) and (13) against the model's ODE (aero/gyro.hpp).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "aero/gyro.hpp"
#include "geom/roots.hpp"
#include "proofs/catalogue/common.hpp"

namespace stabgeom::proofs::builtin::gk23_gyro {
namespace {

const std::string kRadial = kSourceB2 + ", radial correction";
const std::string kIntegral = kSourceB2 + ", integral correction";

// pi to 16 digits, as an enclosure: every statement about pi below holds for both ends.
const Q kPiLo = Q(3141592653589793) / Q(1000000000000000), kPiHi = Q(3141592653589794) / Q(1000000000000000);
const Q kG = fraction(980665, 100000);  // standard gravity, m/s^2

std::string interval(const Q& lo, const Q& hi) { return fmt::format("[{:.7g}, {:.7g}]", to_double(lo), to_double(hi)); }

const char* const kUnits =
    "Units: K in (deg/s)/g, as printed, maps an acceleration in g to a correction rate in deg/s, so the loop gain "
    "g K of (4) is K pi / 180 per second and T = 1 / (g K) = 180 / (pi K) s. ";

// ---------------------------------------------------------------------------------------
// gk23.radial: p + g K = 0 is stable for every K > 0, and (6) is its static error.

Claim radial() {
  Claim c;
  c.id = "gk23.radial";
  c.source = kRadial + ", eq. (1)-(6), Fig. 2";
  c.statement = "Radial correction: the characteristic equation p + gK = 0 is stable for every K > 0; the error is an "
                "aperiodic link with T = 1/(gK), and its static error is (6): dtheta = domega / K + da / g.";
  c.reading = std::string(kUnits) +
              "Checked exactly at each point: the Hurwitz test of s + K (the same root sign as s + K pi / 180: a "
              "positive rescaling of s), and the equilibrium of the error ODE e' = -gK e + K da + domega of (2) "
              "with a drift domega against (6).";
  c.parameters = {positive("K", 1, 10, 1000), linear("domega", Q(0), Q(1)), linear("da", Q(0), fraction(1, 10))};
  c.normalisation = "none: K in (deg/s)/g, domega in deg/s, da in g";
  c.evaluate = [](const Point& p) {
    const Q& k = p[0];
    Evaluation e;
    e.hypothesis = truth(sgn(k) > 0);
    const Coefficients a{k, Q(1)};
    const bool stable = is_stable(a);
    // Equilibrium of e' = -g K e + K da + domega in the article's units (g K e with e in
    // rad is K e in deg/s per g ... the factor pi/180 multiplies every term): e = da + domega / K.
    const Q equilibrium = (k * p[2] + p[1]) / k;
    const Q formula6 = p[1] / k + p[2];
    e.formulas.push_back({"static error (6), rad", "domega/K + da/g = " + to_string(formula6),
                          "equilibrium of (2) = " + to_string(equilibrium), equilibrium == formula6});
    e.conclusion = truth(stable && equilibrium == formula6);
    e.detail = fmt::format("p + gK = p + {} pi/180: {}; static error {:.6g} deg", to_string(k),
                           stable ? "stable, one real root (aperiodic)" : "not stable",
                           to_double(formula6) * 180 / M_PI);
    e.witnesses.push_back(polynomial_witness("s + K (the root's sign as for s + g K)", a));
    return e;
  };
  c.proof = "The only root of p + gK is -gK, negative for every K > 0 (g > 0); a single real root makes the "
            "response e(0) exp(-t / T) monotone, T = 1/(gK). At equilibrium e' = 0: gK e = K da + domega, which is (6) "
            "after dividing by gK (domega in deg/s over K in (deg/s)/g is an acceleration in g, i.e. an angle in rad).";
  return c;
}

// gk23.radial.time-constant: K = 30 (deg/s)/g gives T = 1.91 s.
Claim time_constant() {
  Claim c;
  c.id = "gk23.radial.time-constant";
  c.source = kRadial + ", after eq. (6)";
  c.statement = "K = 30 (deg/s)/g corresponds to the time constant T = 1.91 s.";
  c.reading = std::string(kUnits) + "\"T = 1.91 s\" is read as \"rounds to 1.91\"; pi is enclosed in 16 digits.";
  c.parameters = {fixed("K", Q(30))};
  c.normalisation = "none";
  c.evaluate = [](const Point& p) {
    const Q lo = 180 / (kPiHi * p[0]), hi = 180 / (kPiLo * p[0]);
    Evaluation e;
    const bool ok = rounds_to(lo, fraction(191, 100), 2) && rounds_to(hi, fraction(191, 100), 2);
    e.conclusion = truth(ok);
    e.formulas.push_back({"T = 180 / (pi K)", "1.91 s", interval(lo, hi), ok});
    e.detail = "T = 180 / (pi K) in " + interval(lo, hi) + " s";
    // The transient of Fig. 2, integrated numerically (floating, for the eye).
    const double gk = to_double(p[0]) * M_PI / 180;
    const auto v = aero::simulate_radial(gk, 1, {to_double(hi)});
    e.detail += fmt::format("; the ODE e' = -gK e from e(0) = 1 gives e(T) = {:.6f} (exp(-1) = {:.6f})", v[0],
                            std::exp(-1.0));
    return e;
  };
  c.proof_computed = true;
  c.proof = "A finite computation: T = 180/(30 pi) = 6/pi in " + interval(Q(180) / (kPiHi * 30), Q(180) / (kPiLo * 30)) +
            ", which rounds to 1.91 at both ends.";
  return c;
}

// gk23.radial.static-error: at most 0.76 deg for domega = 0.1 deg/s, da = 0.01 g.
Claim static_error(bool rounded) {
  Claim c;
  c.id = rounded ? "gk23.radial.static-error.rounded" : "gk23.radial.static-error";
  c.source = kRadial + ", after eq. (6)";
  c.statement =
      rounded ? "With K = 30, domega = 0.1 deg/s and da = 0.01 g the static error (6) is 0.76 deg to two decimals, "
                "of which the gyro drift's part is 25 %."
              : "With K = 30 (deg/s)/g, domega = 0.1 deg/s and da = 0.01 g the static error does not exceed "
                "0.76 deg: (0.1/30) 57.325 + 0.01 x 57.325 = 0.19 + 0.57 = 0.76.";
  c.reading = rounded ? "The printed value as a rounding of (6) in degrees (180/pi per rad, pi enclosed)."
                      : "\"Does not exceed 0.76\" read as an upper bound on (6) in degrees, 180/pi per rad. The "
                        "text's own arithmetic uses 57.325 for 180/pi = 57.2958.";
  c.parameters = {fixed("K", Q(30)), fixed("domega", fraction(1, 10)), fixed("da", fraction(1, 100))};
  c.normalisation = "none";
  c.evaluate = [rounded](const Point& p) {
    const Q rad = p[1] / p[0] + p[2];
    const Q lo = rad * 180 / kPiHi, hi = rad * 180 / kPiLo;
    const Q drift_share = (p[1] / p[0]) / rad;
    const Q text = rad * fraction(57325, 1000);
    Evaluation e;
    e.formulas.push_back({"static error, deg", "0.76", interval(lo, hi), rounds_to(lo, fraction(76, 100), 2) &&
                                                                          rounds_to(hi, fraction(76, 100), 2)});
    e.formulas.push_back({"with the text's 57.325", "0.76", to_string(text), text <= fraction(76, 100)});
    e.formulas.push_back({"the drift's share", "25 %", to_string(drift_share), drift_share == fraction(1, 4)});
    if (rounded)
      e.conclusion = truth(e.formulas[0].equal && e.formulas[2].equal);
    else
      e.conclusion = truth(hi <= fraction(76, 100));
    e.detail = "(6) = domega/K + da/g = " + to_string(rad) + " rad = " + interval(lo, hi) + " deg (" +
               fmt::format("{:.4f}", to_double(text)) + " with 57.325); drift share " + to_string(drift_share);
    e.witnesses.push_back({"the static error in rad, exact", to_string(rad), ""});
    return e;
  };
  if (rounded) {
    c.proof_computed = true;
    c.proof = "A finite computation: (1/300 + 1/100) rad = 2.4/pi deg = 0.76394 deg rounds to 0.76, and the drift's "
              "part (1/300) / (4/300) is exactly 1/4.";
  } else {
    c.corrected_by = "gk23.radial.static-error.rounded";
    c.fails_where = "the exact value is 2.4/pi = 0.76394 deg (0.7643 with the text's 57.325): it rounds to 0.76 but "
                    "exceeds it, so 0.76 is not an upper bound";
  }
  return c;
}

// gk23.radial.oscillation: at K = 170..180 oscillations with overshoot can appear.
Claim oscillation() {
  Claim c;
  c.id = "gk23.radial.oscillation";
  c.source = kRadial + ", after eq. (6), Fig. 3";
  c.statement = "At very large K = 170-180 (deg/s)/g harmonic oscillations with overshoot can appear, because of the "
                "integrating link.";
  c.reading = std::string(kUnits) +
              "Checked within the article's model (1)-(5): the error oscillates or overshoots iff the characteristic "
              "polynomial (4) has a non-real root (a real-rooted linear system's free response from rest has no "
              "overshoot when it has one root). The exact check counts the real roots of p + gK (a degree-1 "
              "polynomial has one); the ODE is integrated too, to show the monotone transient.";
  c.parameters = {linear("K", Q(170), Q(180), {Q(170), Q(180)})};
  c.normalisation = "none: K in (deg/s)/g";
  c.evaluate = [](const Point& p) {
    const Coefficients a{p[0], Q(1)};
    Evaluation e;
    // A non-real root iff fewer distinct real roots than the degree (Sturm; p is squarefree).
    const geom::Polynomial poly = polynomial(a);
    const Q bound = geom::cauchy_bound(poly);
    const bool non_real_root = geom::count_real_roots(poly, -bound, bound) < poly.degree();
    e.conclusion = truth(non_real_root);
    const double gk = to_double(p[0]) * M_PI / 180;
    std::vector<double> t;
    for (int i = 0; i <= 200; ++i) t.push_back(5.0 * i / 200 / gk);
    const auto v = aero::simulate_radial(gk, 1, t);
    bool monotone = true;
    for (std::size_t i = 1; i < v.size(); ++i) monotone = monotone && v[i] <= v[i - 1] && v[i] > 0;
    e.detail = fmt::format("(4) = p + {} pi/180 has the single real root {:.6g} 1/s: no oscillation, no overshoot; "
                           "the ODE from e(0) = 1 over 5 T is {} (min {:.3g})",
                           to_string(p[0]), -gk, monotone ? "monotone and positive" : "NOT monotone",
                           *std::min_element(v.begin(), v.end()));
    e.witnesses.push_back(polynomial_witness("s + K, the root's sign and realness as for p + gK", a));
    return e;
  };
  c.fails_where = "for every K > 0 in the article's model: (4) is first order, its only root -gK is real; an "
                  "oscillation needs a second lag (a sensor or filter time constant) that model (1)-(5) does not have";
  return c;
}

// ---------------------------------------------------------------------------------------
// gk23.integral: p^2 + Kd p + omega0^2 is stable iff its coefficients are positive.

const Q kRadiusPrinted = Q(6400000);

Claim integral() {
  Claim c;
  c.id = "gk23.integral";
  c.source = kIntegral + ", eq. (7)-(11)";
  c.statement = "Integral correction: p^2 + Kd p + omega0^2 = 0, omega0 = sqrt(g Kc), is stable iff all its "
                "coefficients are positive; with Kd = 0 the error oscillates undamped at omega0.";
  c.reading = "Checked exactly: the Hurwitz test of s^2 + Kd s + g Kc against Kd > 0 and Kc > 0, for Kc = k / R "
              "(R = 6.4e6 m) of either sign and Kd of either sign, zero included.";
  c.parameters = {linear("Kd", fraction(-1, 100), fraction(1, 100), {Q(0), fraction(5, 1000)}),
                  linear("k", Q(-64), Q(64), {Q(0), Q(1), Q(32), Q(64)})};
  c.normalisation = "Kc = k / R with R = 6.4e6 m (k = 1: Schuler tuning; 32 and 64 as in Fig. 5-6), g = 9.80665";
  c.evaluate = [](const Point& p) {
    const Q w2 = kG * p[1] / kRadiusPrinted;
    const Coefficients a{w2, p[0], Q(1)};
    const bool stable = is_stable(a);
    const bool positive = sgn(p[0]) > 0 && sgn(w2) > 0;
    Evaluation e;
    e.conclusion = truth(stable == positive);
    e.detail = fmt::format("p^2 + {} p + {}: {}; coefficients {}", to_string(p[0]), to_string(w2),
                           stable ? "stable" : "not stable", positive ? "positive" : "not all positive");
    if (sgn(p[0]) == 0 && sgn(w2) > 0)
      e.detail += fmt::format("; Kd = 0: roots +-j omega0, omega0 = {:.6g} 1/s, undamped oscillation with period "
                              "{:.5g} min",
                              std::sqrt(to_double(w2)), 2 * M_PI / std::sqrt(to_double(w2)) / 60);
    e.witnesses.push_back(polynomial_witness("the characteristic polynomial (10)", a));
    return e;
  };
  c.proof = "Routh for n = 2: the first column is 1, Kd, omega0^2, so s^2 + Kd s + omega0^2 is Hurwitz iff Kd > 0 and "
            "omega0^2 > 0. At Kd = 0 its roots are +-j omega0 and the homogeneous solution B sin(omega0 t + phi) does "
            "not decay.";
  return c;
}

// gk23.integral.schuler: Kc = 1/R gives the Schuler period, 84.4 min for R = 6.4e6 m.
Claim schuler(bool mean_radius) {
  Claim c;
  c.id = mean_radius ? "gk23.integral.schuler.mean-radius" : "gk23.integral.schuler";
  c.source = kIntegral + ", after eq. (11), Fig. 5 caption";
  c.statement = mean_radius ? "With Kc = 1/R, R = 6.371e6 m (the mean Earth radius), the period 2 pi / omega0 is "
                              "84.4 min."
                            : "With Kc = 1/R, omega0 = sqrt(g/R) is the Schuler frequency: T_sch = 84.4 min for "
                              "R = 6.4e6 m.";
  c.reading = "The period 2 pi sqrt(R/g) in minutes, g = 9.80665, pi enclosed in 16 digits; \"84.4\" read as "
              "\"rounds to 84.4\" (decided on T^2, no square root).";
  c.parameters = {fixed("R", mean_radius ? Q(6371000) : kRadiusPrinted), fixed("g", kG)};
  c.normalisation = "none";
  c.evaluate = [](const Point& p) {
    // T^2 in min^2 = 4 pi^2 R / g / 3600.
    const Q lo2 = 4 * kPiLo * kPiLo * p[0] / p[1] / 3600, hi2 = 4 * kPiHi * kPiHi * p[0] / p[1] / 3600;
    const Q a = fraction(8435, 100), b = fraction(8445, 100);  // rounds to 84.4 iff T in [84.35, 84.45]
    Evaluation e;
    const bool ok = a * a <= lo2 && hi2 <= b * b;
    e.conclusion = truth(ok);
    const double t = std::sqrt(to_double(lo2));
    e.formulas.push_back({"T_sch = 2 pi sqrt(R/g)", "84.4 min", fmt::format("{:.4f} min", t), ok});
    e.detail = fmt::format("T^2 in [{:.6f}, {:.6f}] min^2, T = {:.4f} min (84.4 needs T^2 in [{}, {}])",
                           to_double(lo2), to_double(hi2), t, to_double(a * a), to_double(b * b));
    e.witnesses.push_back({"T^2 in min^2, lower end (exact)", to_string(lo2), ""});
    return e;
  };
  if (mean_radius) {
    c.proof_computed = true;
    c.proof = "A finite computation: T^2 = 4 pi^2 R / g lies in [84.35^2, 84.45^2] min^2 for both ends of pi's "
              "enclosure.";
  } else {
    c.corrected_by = "gk23.integral.schuler.mean-radius";
    c.fails_where = "R = 6.4e6 m gives 84.60 min (84.58 with g = 9.81); the printed 84.4 min is the period for the "
                    "mean radius 6.371e6 m (84.36 min)";
  }
  return c;
}

// gk23.integral.response: (12) and (13) against the model's ODE.
Claim response(bool corrected) {
  Claim c;
  c.id = corrected ? "gk23.integral.response.corrected" : "gk23.integral.response";
  c.source = kIntegral + ", eq. (11)-(13), Fig. 5";
  c.statement = corrected ? "With Kd = 0, the error responses are (12) dtheta_a = (dA Kc / omega0^2)(1 - cos omega0 t) "
                            "and dtheta_w = (domega / omega0) sin omega0 t."
                          : "With Kd = 0, the error responses to an accelerometer bias dA and a gyro drift domega are "
                            "(12) dtheta_a = (dA Kc / omega0^2)(1 - cos omega0 t) and (13) dtheta_w = "
                            "(domega Kc / omega0) sin omega0 t.";
  c.reading =
      "The model of Fig. 4 and (7): the gyro integrates its drift, e' = v + domega, and the correction rate v "
      "passes the accelerometer signal through Kc / (p + Kd): v' = -Kd v + Kc (-g e + dA); from rest at t = 0 "
      "(aero/gyro.hpp). Exact: GiNaC substitutes each formula into e'' + omega0^2 e = Kc dA (Kd = 0) and checks "
      "e(0) = 0 and e'(0) = domega (0 for (12)); at each point the printed e'(0) is compared exactly. Floating: "
      "Boost.Odeint's Dormand-Prince (tolerance 1e-12) integrates the model over two periods and the evaluation "
      "reports each formula's largest deviation from it, relative to the formula's amplitude.";
  c.parameters = {positive("k", 1, 1, 64), positive("dA", 1, 10000, 1), {"domega", Q(1) / Q(10000000), fraction(1, 1000)}};
  c.parameters.back().special = {fraction(124, 1000000)};  // 0.0071 deg/s of Fig. 5, in rad/s (about)
  c.parameters.push_back(fixed("Kd", Q(0)));
  c.normalisation = "Kc = k / R, R = 6.4e6 m, g = 9.80665; dA in m/s^2, domega in rad/s";
  c.evaluate = [corrected](const Point& p) {
    const auto& checks = aero::integral_response_checks();
    const Q kc = p[0] / kRadiusPrinted;
    Evaluation e;
    bool ok = true;
    for (const auto& r : checks) {
      using Formula = aero::ResponseCheck::Formula;
      const bool printed13 = r.formula == Formula::drift_13_printed;
      if (r.formula == (corrected ? Formula::drift_13_printed : Formula::drift_13_corrected)) continue;
      e.formulas.push_back({r.name + ": solves the ODE, e(0) = 0", "yes", r.solves_ode && r.initial_value ? "yes" : "no",
                            r.solves_ode && r.initial_value});
      // e'(0) at this point: Kc domega for the printed (13), domega for the corrected one.
      const bool slope = printed13 ? kc * p[2] == p[2] : r.initial_slope;
      e.formulas.push_back({r.name + ": e'(0)", r.formula == Formula::accelerometer_12 ? "0" : "domega = " + to_string(p[2]),
                            printed13 ? "Kc domega = " + to_string(Q(kc * p[2])) : r.slope, slope});
      ok = ok && r.solves_ode && r.initial_value && slope;
      if (printed13) e.witnesses.push_back({"e'(0) of (13) as printed, exact (the model needs domega)", to_string(Q(kc * p[2])), ""});
    }
    e.conclusion = truth(ok);
    // The numerical solution against the formulas.
    aero::IntegralGyro g;
    g.kc = to_double(kc), g.g = to_double(kG);
    const double w0 = std::sqrt(g.g * g.kc);
    std::vector<double> t;
    for (int i = 0; i <= 400; ++i) t.push_back(2 * (2 * M_PI / w0) * i / 400);
    auto deviation = [&](const std::vector<double>& ode, auto formula) {
      double d = 0, amp = 0;
      for (std::size_t i = 0; i < t.size(); ++i) d = std::max(d, std::abs(ode[i] - formula(t[i]))), amp = std::max(amp, std::abs(formula(t[i])));
      return d / amp;
    };
    aero::IntegralGyro ga = g, gw = g;
    ga.delta_a = to_double(p[1]), gw.delta_w = to_double(p[2]);
    const auto ea = aero::simulate_integral(ga, t), ew = aero::simulate_integral(gw, t);
    const double dA = ga.delta_a, dw = gw.delta_w;
    const double d12 = deviation(ea, [&](double s) { return dA * g.kc / (w0 * w0) * (1 - std::cos(w0 * s)); });
    const double d13 = deviation(ew, [&](double s) { return dw * g.kc / w0 * std::sin(w0 * s); });
    const double d13c = deviation(ew, [&](double s) { return dw / w0 * std::sin(w0 * s); });
    e.detail = fmt::format("Kc = {:.4g} 1/m, omega0 = {:.6g} 1/s (period {:.4g} min); ODE against (12): {:.2g}, "
                           "against (13) as printed: {:.4g}, against domega/omega0 sin omega0 t: {:.2g} (largest "
                           "deviation over two periods / the formula's amplitude); drift amplitude {:.4g} deg",
                           g.kc, w0, 2 * M_PI / w0 / 60, d12, d13, d13c, dw / w0 * 180 / M_PI);
    return e;
  };
  if (corrected) {
    c.proof_computed = true;
    c.proof = "Symbolic (GiNaC, aero::integral_response_checks): each formula's residual in e'' + omega0^2 e = Kc dA "
              "(resp. = 0) expands to 0, e(0) = 0, and e'(0) is 0 for (12) and domega for the drift (from e' = v + "
              "domega, v(0) = 0). By hand: (dA Kc/omega0^2)(1 - cos) has second derivative dA Kc cos, and "
              "(domega/omega0) sin has slope domega at 0.";
  } else {
    c.corrected_by = "gk23.integral.response.corrected";
    c.fails_where = "(12) holds; (13) has e'(0) = Kc domega instead of domega, off by the factor Kc (1/m, so (13) is "
                    "not even dimensionally an angle): it holds only where Kc = 1 m^-1";
  }
  return c;
}

const bool registered = register_claim(radial()) && register_claim(time_constant()) &&
                        register_claim(static_error(false)) && register_claim(static_error(true)) &&
                        register_claim(oscillation()) && register_claim(integral()) && register_claim(schuler(false)) &&
                        register_claim(schuler(true)) && register_claim(response(false)) &&
                        register_claim(response(true));

}  // namespace
}  // namespace stabgeom::proofs::builtin::gk23_gyro
