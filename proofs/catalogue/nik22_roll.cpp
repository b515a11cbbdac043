// nik22.roll.*: the roll channel of source A's appendix (an Il-96-300 class aircraft): the
// closed-loop polynomial, the atmosphere and T_omega approximations, the example's
// constants, and the adaptation algorithm, in the text's reduced model and in a model built
// consistently from (1.1)-(1.9) with the standard atmosphere (aero/).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <complex>

#include "aero/atmosphere.hpp"
#include "aero/fit.hpp"
#include "aero/roll_channel.hpp"
#include "geom/hurwitz.hpp"
#include "proofs/catalogue/common.hpp"

namespace stabgeom::proofs::builtin::nik22_roll {
namespace {

using aero::FlightPoint;

const std::string kAppendix = kSourceA + ", Appendix";

// The relative error |approx - exact| / |exact|, exact.
Q relative_error(const Q& approx, const Q& exact) { return abs(approx - exact) / abs(exact); }
std::string percent(const Q& q) { return fmt::format("{:.4g} %", 100 * to_double(q)); }

// ---------------------------------------------------------------------------------------
// nik22.roll.coefficients: (1.9) is the closed loop of (1.1).

Claim coefficients() {
  Claim c;
  c.id = "nik22.roll.coefficients";
  c.source = kAppendix + " §1, eq. (1.1)-(1.9)";
  c.statement = "The closed roll channel with open loop (1.1) has the fourth-order characteristic polynomial with "
                "coefficients (1.9).";
  c.reading =
      "The characteristic polynomial is the numerator of 1 + L(s) for L of (1.1), divided by Mx^omega_x so that "
      "a1 = 1 at zero gains, with Mx^omega_x, Mx^delta from (1.2), (1.3) and q = rho V^2 / 2. It is derived twice, "
      "independently of (1.9): symbolically with GiNaC (every quantity a symbol) and, at each checked point, by "
      "exact polynomial arithmetic over Q; both are compared with (1.9), which uses (1.6) and (1.8). The aircraft "
      "data are the example's (S, l, m_omega, m_delta); (1.7) repeats (1.2).";
  c.parameters = {linear("rho", fraction(1, 20), fraction(13, 10)), linear("V", Q(30), Q(300)),
                  positive("J", 1000000, 1, 20000000),          linear("k_gamma", Q(0), Q(100)),
                  linear("k_omega", Q(0), Q(100)),               positive("T1", 1, 100, 1),
                  positive("T2", 1, 100, 1)};
  c.normalisation = "none: physical units (kg/m^3, m/s, kg m^2, s); gains and time constants over wide ranges";
  c.evaluate = [](const Point& p) {
    const aero::Aircraft a = aero::il96();
    const auto aero_c = aero::aerodynamic_coefficients(a, p[0], p[1], p[2]);
    const Coefficients derived = aero::closed_loop(aero_c, p[3], p[4], p[5], p[6]);
    const Coefficients printed = aero::printed_coefficients(a, p[0], p[1], p[2], p[3], p[4], p[5], p[6]);
    Evaluation e;
    bool identical = true;
    for (const auto& id : aero::roll_identities()) {
      e.formulas.push_back({id.name + ", symbolic", id.printed, id.derived, id.identical});
      identical = identical && id.identical;
    }
    for (std::size_t k = 0; k < 5; ++k)
      e.formulas.push_back({"a" + std::to_string(k) + " at this point", to_string(printed[k]), to_string(derived[k]),
                            printed[k] == derived[k]});
    e.conclusion = truth(identical && derived == printed);
    e.detail = "numerator of 1 + L(s) / Mx^omega_x = " + geom::to_string(polynomial(derived)) +
               "; (1.9) gives " + geom::to_string(polynomial(printed)) +
               (e.conclusion == Truth::yes ? " (equal)" : " (different)");
    e.witnesses.push_back(polynomial_witness("the closed-loop polynomial", derived));
    return e;
  };
  c.proof_computed = true;
  c.proof =
      "GiNaC normalises 1 + L(s) with every quantity a symbol; its numerator divided by its s^1 coefficient at zero "
      "gains has, for each power of s, a coefficient whose difference from (1.9) (with (1.2), (1.3), (1.6), (1.8) "
      "substituted) normalises to 0, and so do Md/Mw - (1.6) and 1/Mw - (1.8) (aero::roll_identities; each "
      "evaluation lists them). By hand: s (s + Mw)(T1 s + 1)(T2 s + 1) + Md (kw s + kg) over Mw has "
      "a0 = (Md/Mw) kg, a1 = (Md/Mw) kw + 1 and a2..a4 the elementary symmetric functions of 1/Mw, T1, T2.";
  return c;
}

// ---------------------------------------------------------------------------------------
// nik22.roll.atmosphere: (2.4) and (2.5) against the standard atmosphere.

const Q kTolerance = fraction(1, 100);
const std::string kToleranceReading =
    "The text gives no accuracy; \"approximates\" is read as a relative error of at most 1 % at every altitude of "
    "0-12 km (the evaluation reports the error itself, so any other tolerance can be read off). The standard "
    "atmosphere is computed from its defining formulas (aero/atmosphere.hpp) and rounded to 20 significant digits; "
    "the comparison is exact for those rationals.";

using aero::density_fit;
using aero::sound_fit;

// (3.7)'s product as printed, x_rho(h) (1 - 0.8522 h); (3.6)'s has sound_fit(h) instead.
template <class T>
T printed_product(const T& h) {
  return density_fit(h) * (T(1) - T(8522) / T(10000) * h);
}

// The least-squares fits at 1-km steps over 0..12 km (MATLAB's polyfit, which the text
// names), as text: what the printed polynomials are compared with. Computed once.
const std::string& fits_text() {
  static const std::string text = [] {
    const auto x = aero::grid(0, 1, 12);
    std::vector<double> rho, a, y37, y36;
    for (double h : x) {
      const auto s = aero::standard_atmosphere(h * 12000);
      rho.push_back(s.density / to_double(aero::kRhoMax)), a.push_back(s.speed_of_sound / to_double(aero::kSoundMax));
      y37.push_back(printed_product(h)), y36.push_back(density_fit(h) * sound_fit(h));
    }
    const auto pr = aero::polyfit(x, rho, 2), pa = aero::polyfit(x, a, 1), p37 = aero::polyfit(x, y37, 2),
               p36 = aero::polyfit(x, y36, 2);
    return fmt::format(
        "least squares at 1-km steps (floating, for identification): rho / 1.225 ~ {:.4f} {:+.4f} h {:+.4f} h^2; "
        "a / 340.3 ~ {:.4f} {:+.4f} h; x_rho (1 - 0.8522 h) ~ {:.4f} {:+.4f} h {:+.4f} h^2; x_rho (1 - 0.1363 h) ~ "
        "{:.4f} {:+.4f} h {:+.4f} h^2",
        pr[0], pr[1], pr[2], pa[0], pa[1], p37[0], p37[1], p37[2], p36[0], p36[1], p36[2]);
  }();
  return text;
}

Claim atmosphere(bool density) {
  Claim c;
  c.id = density ? "nik22.roll.atmosphere" : "nik22.roll.atmosphere.sound";
  c.source = kAppendix + (density ? " §2 A), eq. (2.4), Fig. 2.1" : " §2 B), eq. (2.5), Fig. 2.2");
  c.statement = density ? "rho(h) = rho_max (0.9957 - 1.0912 h + 0.3567 h^2), rho_max = 1.2250 kg/m^3, h = H / 12 km, "
                          "approximates the standard atmosphere (GOST 4401-81) for 0 <= H <= 12 km."
                        : "a(h) = 340.3 (1 - 0.1363 h) m/s, h = H / 12 km, approximates the speed of sound of the "
                          "standard atmosphere (GOST 4401-81) for 0 <= H <= 12 km.";
  c.reading = kToleranceReading + (density ? " The density fit is the least-squares quadratic of GOST's density at "
                                             "1-km steps, to all four printed digits."
                                           : " The printed slope is not the least-squares line at 1-km steps "
                                             "(0.1405, see the evaluation), and no grid tried reproduces it.");
  c.parameters = {linear("H", Q(0), Q(12000), {Q(0), Q(11000), Q(12000)}), fixed("tol", kTolerance)};
  c.normalisation = "none: the geometric altitude H in metres";
  c.evaluate = [density](const Point& p) {
    const auto s = aero::standard_atmosphere_q(p[0]);
    const Q h = p[0] / 12000;
    const Q approx = density ? Q(aero::kRhoMax * density_fit(h)) : Q(aero::kSoundMax * sound_fit(h));
    const Q exact = density ? s.density : s.speed_of_sound;
    const Q err = relative_error(approx, exact);
    Evaluation e;
    e.conclusion = truth(err <= p[1]);
    e.detail = fmt::format("H = {} m: {} = {:.6g}, standard atmosphere {:.6g} (T = {:.5g} K), relative error {}; {}",
                           to_string(p[0]), density ? "(2.4)" : "(2.5)", to_double(approx), to_double(exact),
                           to_double(s.temperature), percent(err), fits_text());
    e.witnesses.push_back({"the relative error, exact for the 20-digit atmosphere", to_string(err), ""});
    return e;
  };
  c.margin = [density](const std::vector<double>& v) {
    const auto s = aero::standard_atmosphere(v[0]);
    const double h = v[0] / 12000;
    const double approx = density ? to_double(aero::kRhoMax) * density_fit(h) : to_double(aero::kSoundMax) * sound_fit(h);
    const double exact = density ? s.density : s.speed_of_sound;
    return std::abs(approx - exact) / exact / v[1] - 1;
  };
  return c;
}

// ---------------------------------------------------------------------------------------
// nik22.roll.approximations: (3.4), (3.7), (3.8) and T_omega (3.10) against (3.6).

Claim approximations(bool product) {
  Claim c;
  c.id = product ? "nik22.roll.approximations.product" : "nik22.roll.approximations";
  c.source = kAppendix + " §3, eq. (3.4)-(3.11)";
  c.statement = product ? "Y = 0.9884 - 1.7731 h + 0.8306 h^2 approximates the product (3.7), "
                          "(0.9957 - 1.0912 h + 0.3567 h^2)(1 - 0.8522 h), for 0 <= h <= 1."
                        : "The product in the denominator of (3.6) is approximated by Y = 1.00 - 1.77 h + 0.83 h^2 "
                          "(3.7)-(3.8), giving T_omega (3.10) with B1 (3.11).";
  c.reading =
      kToleranceReading +
      (product ? " Here the printed fit is compared with the product (3.7) as printed."
               : " (3.6) has the denominator x_rho(h) (1 - 0.1363 h) (from (2.4) and (3.3)); (3.7) writes "
                 "(1 - 0.8522 h) instead, and (3.8) rounds the fit of that product. So T_omega (3.10) = "
                 "(3.6) x_rho (1 - 0.1363 h) / Y: the relative error of T_omega is that of Y against (3.6)'s "
                 "denominator, for every M and jx. Also checked: (3.4) against (2.4), and 104.217 of (3.6).");
  c.parameters = {linear("h", Q(0), Q(1), {Q(0), Q(1)}), fixed("tol", kTolerance)};
  c.normalisation = "none: h = H / 12 km";
  c.evaluate = [product](const Point& p) {
    const Q& h = p[0];
    const Q y = product ? aero::y_fit(h) : aero::y_rounded(h);
    const Q target = product ? printed_product(h) : Q(density_fit(h) * sound_fit(h));
    const Q err = relative_error(y, target);
    Evaluation e;
    e.conclusion = truth(err <= p[1]);
    e.detail = fmt::format("h = {}: Y = {:.6g}, {} = {:.6g}, relative error {} (T_omega (3.10) is off by the "
                           "factor {:.6g} against (3.6)); {}",
                           to_string(h), to_double(y), product ? "(3.7)" : "x_rho (1 - 0.1363 h)", to_double(target),
                           percent(err), to_double(target / y), fits_text());
    // The other formulas of §3, exactly.
    const Q rho34_0 = fraction(12250, 10000) * fraction(12197, 10000);
    const Q rho_max_x_rho_0 = aero::kRhoMax * density_fit(Q(0));
    e.formulas.push_back({"(3.4) at h = 0: rho(0)", "1.2250 x 1.2197 = " + to_string(rho34_0),
                          "rho_max x_rho(0) = " + to_string(rho_max_x_rho_0), rho34_0 == rho_max_x_rho_0});
    // (3.4)'s coefficients against rho_max times those of (2.4), to (3.4)'s four decimals.
    const Q c0 = aero::kRhoMax * density_fit(Q(0)), c2 = aero::kRhoMax * (density_fit(Q(1)) + density_fit(Q(-1))) / 2 - c0,
            c1 = aero::kRhoMax * density_fit(Q(1)) - c0 - c2;
    e.formulas.push_back({"(3.4): its coefficients against 1.225 x those of (2.4), rounded to 4 decimals (1.225 x "
                          "0.3567 = 0.436958, printed truncated)",
                          "1.2197, -1.3367, 0.4369",
                          fmt::format("{:.4f}, {:.4f}, {:.4f}", to_double(c0), to_double(c1), to_double(c2)),
                          rounds_to(c0, fraction(12197, 10000), 4) && rounds_to(c1, fraction(-13367, 10000), 4) &&
                              rounds_to(c2, fraction(4369, 10000), 4)});
    const Q divisor = aero::example_constants(aero::il96()).divisor_from_3_2;
    e.formulas.push_back({"104.217 of (3.6) = rho_max a_max / 4", "104.217", to_string(divisor),
                          abs(divisor - fraction(104217, 1000)) < fraction(1, 1000)});
    const Q factor37 = fraction(8522, 10000), factor36 = fraction(1363, 10000);
    e.formulas.push_back({"the factor of (3.7)", "(1 - 0.8522 h)", "(1 - 0.1363 h), from (3.6)", factor37 == factor36});
    e.witnesses.push_back({"the relative error of Y, exact", to_string(err), ""});
    return e;
  };
  c.margin = [product](const std::vector<double>& v) {
    const double h = v[0];
    const double y = product ? aero::y_fit(h) : aero::y_rounded(h);
    const double t = product ? printed_product(h) : density_fit(h) * sound_fit(h);
    return std::abs(y - t) / std::abs(t) / v[1] - 1;
  };
  return c;
}

// ---------------------------------------------------------------------------------------
// nik22.roll.example-constants: B0 and B1 for the example aircraft.

Claim example_constants(bool from_1_9) {
  Claim c;
  c.id = from_1_9 ? "nik22.roll.example-constants.b0-from-1.9" : "nik22.roll.example-constants";
  c.source = kAppendix + " §3, eq. (3.11), (3.13), example";
  c.statement = from_1_9 ? "B0 of (3.12), the factor that turns (1.9)'s a0 = (2/l)(m_delta/m_omega) V kg into "
                           "B0 (1 - 0.14 h) M kg with V = 340.3 (1 - 0.1363 h) M, is 3.41 for the example."
                         : "For Jx max = 20e6, S = 350 m^2, l = 57.7 m, m_omega = 0.4080, m_delta = 0.2358: "
                           "B0 = (340.3 / l)(m_delta / m_omega) ~ 3.41 (3.13) and B1 = Jx max / (104.2 m_omega S "
                           "l^2) ~ 0.40 (3.11).";
  c.reading = from_1_9 ? "B0 is recomputed from its defining role: (1.9) has the factor 2 / l, so B0 = 2 x 340.3 / l "
                         "x m_delta / m_omega; \"is 3.41\" is read as \"rounds to 3.41\"."
                       : "Both formulas evaluated exactly with the printed data; \"~\" is read as \"rounds to the "
                         "printed digits\". The data's own products are checked too: m_omega = 0.44 x 1.03 x 0.9 "
                         "(the OCR's \"÷\" read as a product) and the printed product for m_delta.";
  c.parameters = {fixed("Jxmax", Q(20000000)), fixed("S", Q(350)), fixed("l", fraction(577, 10)),
                  fixed("m_omega", fraction(408, 1000)), fixed("m_delta", fraction(2358, 10000))};
  c.normalisation = "none: the example's data, fixed";
  c.evaluate = [from_1_9](const Point& p) {
    const aero::Aircraft a{p[0], p[1], p[2], p[3], p[4]};
    const auto k = aero::example_constants(a);
    Evaluation e;
    if (from_1_9) {
      e.conclusion = truth(rounds_to(k.b0_from_1_9, fraction(341, 100), 2));
      e.detail = fmt::format("B0 from (1.9) and (3.3) = 2 x 340.3 / l x m_delta / m_omega = {:.6g}; (3.13) gives "
                             "{:.6g}, half of it",
                             to_double(k.b0_from_1_9), to_double(k.b0_printed_formula));
      e.formulas.push_back({"B0", "3.41", to_string(k.b0_from_1_9), e.conclusion == Truth::yes});
      e.witnesses.push_back({"B0 from (1.9), exact", to_string(k.b0_from_1_9), ""});
    } else {
      const bool b0 = rounds_to(k.b0_printed_formula, fraction(341, 100), 2);
      const bool b1 = rounds_to(k.b1_printed_formula, fraction(40, 100), 2);
      e.conclusion = truth(b0 && b1);
      e.formulas.push_back({"B0 (3.13)", "3.41", to_string(k.b0_printed_formula), b0});
      e.formulas.push_back({"B1 (3.11)", "0.40", to_string(k.b1_printed_formula), b1});
      e.formulas.push_back({"104.2 of (3.11) = 1.225 x 340.3 / 4 (from (3.2))", "104.2",
                            to_string(k.divisor_from_3_2), rounds_to(k.divisor_from_3_2, fraction(1042, 10), 1)});
      const Q m_omega = fraction(44, 100) * fraction(103, 100) * fraction(9, 10);
      e.formulas.push_back({"m_omega = 0.44 x 1.03 x 0.9", "0.4080", to_string(m_omega),
                            rounds_to(m_omega, fraction(408, 1000), 4)});
      const Q m_delta = fraction(65, 10000) * fraction(67, 1000) * fraction(875, 1000) * fraction(573, 10);
      e.formulas.push_back({"m_delta = 0.0065 x (0.67 / 10) x 1.0 x 0.875 x 57.3 (as OCR'd)", "0.2358",
                            to_string(m_delta), rounds_to(m_delta, fraction(2358, 10000), 4)});
      e.detail = fmt::format("B0 = {:.6g}, B1 = {:.6g} (B1 with 104.217: {:.6g}); the printed product for m_delta "
                             "evaluates to {:.6g}, not 0.2358 (the OCR'd formula may be garbled; 0.2358 is used)",
                             to_double(k.b0_printed_formula), to_double(k.b1_printed_formula),
                             to_double(k.b1_from_3_2), to_double(m_delta));
    }
    return e;
  };
  if (from_1_9) {
    c.fails_where = "B0 = 6.817: (3.13) drops the factor 2 of (1.6) and (1.9); the example's a0 and a1 - 1 of "
                    "(3.12) are half of the physical ones";
  } else {
    c.proof_computed = true;
    c.proof = "A finite computation: the formulas are evaluated exactly at the fixed data (no free parameter).";
  }
  return c;
}

// ---------------------------------------------------------------------------------------
// nik22.roll.adaptation: the algorithm's gains, stable and inside the sector.

// The prescribed oscillation degree: roots with |Im s| < mu |Re s|.
const Q kMu = fraction(1732, 1000);

enum class Plant { reduced, physical };

// The algorithm's options with the text's discrepancies corrected.
aero::AdaptationOptions corrected_options(Plant plant) {
  aero::AdaptationOptions o;
  o.kw_altitude = fraction(14, 100);
  if (plant == Plant::physical) o.fitted_denominator = false, o.gain_scale = fraction(1, 2);
  return o;
}

struct AdaptationSetup {
  Plant plant;
  bool corrected;  // the algorithm with the text's discrepancies corrected
  aero::AdaptationOptions options() const { return corrected ? corrected_options(plant) : aero::AdaptationOptions{}; }
};

// The plant at one flight point: its closed loop for any gains. The physical plant's
// aerodynamic coefficients (the standard atmosphere, in MPFR) are computed once.
class PlantAt {
 public:
  PlantAt(Plant kind, const FlightPoint& f) : kind_(kind), f_(f) {
    if (kind == Plant::physical) aerodynamics_ = aero::physical_aerodynamics(aero::il96(), f);
  }
  Coefficients operator()(const Q& kg, const Q& kw) const {
    return kind_ == Plant::physical ? aero::closed_loop(aerodynamics_, kg, kw, f_.t1, f_.t2)
                                    : aero::reduced_model(f_, kg, kw);
  }

 private:
  Plant kind_;
  FlightPoint f_;
  aero::Aerodynamics aerodynamics_;
};

// The flight point of a claim point: M, h, jx, T1, T2, then mu.
FlightPoint flight(const Point& p) { return {p[0], p[1], p[2], p[3], p[4]}; }

std::vector<std::complex<double>> roots(const Coefficients& a) {
  std::vector<double> d;
  for (const Q& q : a) d.push_back(to_double(q));
  return float_roots(d);
}

// The oscillation degree max |Im| / -Re over the roots (infinite when a root has Re >= 0).
double oscillation(const Coefficients& a) {
  double m = 0;
  for (const auto& z : roots(a)) m = z.real() >= 0 ? INFINITY : std::max(m, std::abs(z.imag()) / -z.real());
  return m;
}

// Positive iff some root is outside the open sector: max (|Im z| + mu Re z) / |z|.
double sector_margin(const Coefficients& a, double mu) {
  double m = -INFINITY;
  for (const auto& z : roots(a)) m = std::max(m, (std::abs(z.imag()) + mu * z.real()) / std::abs(z));
  return m;
}

// The (k_gamma, k_omega) section of the plant at f: the coefficients are affine in the gains.
geom::Section gain_section(const PlantAt& plant) {
  const geom::Polynomial p0 = polynomial(plant(Q(0), Q(0)));
  geom::Section s{p0, polynomial(plant(Q(1), Q(0))) - p0, polynomial(plant(Q(0), Q(1))) - p0,
                  "k_gamma", "k_omega_x", geom::Gamma::hurwitz()};
  return s;
}

std::string describe_gains(const aero::Gains& g) {
  return fmt::format("T_omega = {:.5g} s, C2 = {:.5g}, C3 = {:.5g}, C4 = {:.5g}, omega = {:.5g}, k_gamma = {:.5g}, "
                     "k_omega_x = {:.5g}",
                     to_double(g.t_omega), to_double(g.c2), to_double(g.c3), to_double(g.c4), to_double(g.omega),
                     to_double(g.k_gamma), to_double(g.k_omega));
}

// Stable and in the sector, exactly, for the gains of `o` on `plant` at f.
struct GainVerdict {
  aero::Gains gains;
  Coefficients a;
  bool stable = false, sector = false;
};
GainVerdict judge(const PlantAt& plant, const FlightPoint& f, const aero::AdaptationOptions& o, const Q& mu) {
  GainVerdict v;
  v.gains = aero::adaptation_gains(f, o);
  v.a = plant(v.gains.k_gamma, v.gains.k_omega);
  v.stable = is_stable(v.a);
  v.sector = v.stable && geom::is_sector_stable(polynomial(v.a), mu);
  return v;
}

std::string verdict_text(const GainVerdict& v) {
  return v.sector ? "stable, in the sector" : v.stable ? "stable, outside the sector" : "unstable";
}


Claim adaptation(const std::string& id, Plant plant, bool corrected, bool example) {
  Claim c;
  c.id = id;
  c.source = kAppendix + " §4, eq. (4.3)-(4.8), Fig. 4.1" + (plant == Plant::physical ? "; §1, (1.1)-(1.9)" : "");
  c.statement = "The adaptation algorithm omega = 0.44 C2/C3, k_gamma = 0.14 C2 omega^2/((1 - 0.14 h) M), k_omega_x "
                "= (2 omega (C2 - 4 C4 omega^2) - 1)/(3.41 (1 - 0.4 h) M) yields gains inside the stability region "
                "and inside the sector-stability (prescribed oscillation) region" +
                std::string(example ? ", at H = 10 km, M = 0.79." : ", across the flight envelope (M, h, jx, T1, T2).");
  std::string reading =
      "Conclusion: the closed loop at the algorithm's gains is Hurwitz and every root s has |Im s| < mu |Re s| (exact: "
      "geom::is_sector_stable). The text gives neither mu nor T1, T2 (nor jx for the example). mu = 1.732 ~ tan 60 "
      "deg (damping ratio 0.5): the algorithm with (4.8)'s 0.4 corrected to 0.14 puts the dominant pair at |Im/Re| "
      "= 1.731 at every point tried, which identifies its design sector; each evaluation reports the oscillation "
      "degree itself. ";
  reading += plant == Plant::reduced
                 ? "Plant: the text's reduced model (3.12) with B0 = 3.41 and T_omega (3.10), B1 = 0.40 -- the "
                   "model the algorithm assumes. "
                 : "Plant: built consistently from (1.1)-(1.9): V = M a(H), rho(H) from the standard atmosphere "
                   "(20 digits), J = jx Jx max, the closed loop of (1.1) by polynomial arithmetic; the algorithm still "
                   "runs on its own estimates (4.4). ";
  if (corrected)
    reading += plant == Plant::reduced
                   ? "Algorithm corrected: (1 - 0.14 h) in (4.8), as in (3.12) and (4.7)."
                   : "Algorithm corrected for all three discrepancies: (1 - 0.14 h) in (4.8); T_omega with (3.6)'s "
                     "own denominator x_rho (1 - 0.1363 h) instead of Y (3.8); gains halved for B0 = 6.82 (1.9) "
                     "instead of 3.41 (3.13).";
  else
    reading += "Algorithm as printed. Each evaluation also reports the effect of each correction at its point.";
  c.reading = reading;
  if (example)
    c.parameters = {fixed("M", fraction(79, 100)), fixed("h", fraction(5, 6))};
  else
    c.parameters = {linear("M", fraction(2, 5), fraction(17, 20), {fraction(2, 5), fraction(17, 20)}),
                    linear("h", Q(0), Q(1), {Q(0), fraction(5, 6), Q(1)})};
  c.parameters.push_back(linear("jx", fraction(1, 2), Q(1), {fraction(1, 2), Q(1)}));
  c.parameters.push_back({"T1", fraction(1, 50), fraction(1, 5), false, false, {fraction(1, 50), fraction(1, 5)}});
  c.parameters.push_back({"T2", fraction(1, 50), fraction(1, 5), false, false, {fraction(1, 50), fraction(1, 5)}});
  c.parameters.push_back(fixed("mu", kMu));
  c.normalisation =
      "none: physical ranges, stated because the text gives none: M in [0.4, 0.85] and h in [0, 1] (a box around "
      "the envelope of an Il-96-300 class airliner: 0-12 km), jx in [0.5, 1] (fuel and payload), actuator time "
      "constants T1, T2 in [0.02, 0.2] s";
  const AdaptationSetup setup{plant, corrected};
  c.evaluate = [setup](const Point& p) {
    const FlightPoint f = flight(p);
    const Q& mu = p[5];
    const PlantAt plant_here(setup.plant, f);
    const GainVerdict v = judge(plant_here, f, setup.options(), mu);
    Evaluation e;
    e.conclusion = truth(v.sector);
    e.detail = describe_gains(v.gains) + "; P = " + describe(v.a) + fmt::format(
                   ": {} (oscillation degree {:.5g} against mu = {})", verdict_text(v), oscillation(v.a),
                   to_string(mu));
    if (!setup.corrected) {
      // The effect of each correction at this point.
      auto with = [&](const std::string& what, aero::AdaptationOptions o) {
        const GainVerdict w = judge(plant_here, f, o, mu);
        e.detail += fmt::format("; {}: {} (oscillation {:.4g})", what, verdict_text(w), oscillation(w.a));
      };
      aero::AdaptationOptions o;
      o.kw_altitude = fraction(14, 100);
      with("with (4.8)'s 0.4 -> 0.14", o);
      if (setup.plant == Plant::physical) {
        aero::AdaptationOptions o2;
        o2.fitted_denominator = false;
        with("with T_omega from (3.6) instead of Y (3.8)", o2);
        aero::AdaptationOptions o3;
        o3.gain_scale = fraction(1, 2);
        with("with B0 = 6.82 (gains halved)", o3);
        with("with all three", corrected_options(setup.plant));
      }
    }
    e.witnesses.push_back(polynomial_witness("the closed-loop polynomial at the algorithm's gains", v.a));
    if (v.stable) {  // otherwise the Hurwitz witness already refutes
      const geom::Polynomial sector = geom::sector_polynomial(polynomial(v.a), mu);
      const Coefficients sp(sector.coefficients().begin(), sector.coefficients().end());
      e.witnesses.push_back(polynomial_witness("|P(w (mu - j))|^2, Hurwitz iff P is in the sector", sp));
    }
    // The plot: the exact sector region of the gains plane (the Hurwitz region beside it).
    e.plot = gain_section(plant_here);
    e.plot->gamma = geom::Gamma::sector(mu);
    e.marks.push_back({"the algorithm's gains (k_gamma, k_omega_x)", {v.gains.k_gamma, v.gains.k_omega}});
    if (!setup.corrected) {
      const aero::Gains g = aero::adaptation_gains(f, corrected_options(setup.plant));
      e.marks.push_back({"the corrected algorithm's gains", {g.k_gamma, g.k_omega}});
    }
    return e;
  };
  c.margin = [setup](const std::vector<double>& v) {
    const FlightPoint f{Q(v[0]), Q(v[1]), Q(v[2]), Q(v[3]), Q(v[4])};
    const aero::Gains g = aero::adaptation_gains(f, setup.options());
    return sector_margin(PlantAt(setup.plant, f)(g.k_gamma, g.k_omega), v[5]);
  };
  return c;
}

const bool registered =
    register_claim(coefficients()) && register_claim(atmosphere(true)) && register_claim(atmosphere(false)) &&
    register_claim(approximations(false)) && register_claim(approximations(true)) &&
    register_claim(example_constants(false)) && register_claim(example_constants(true)) &&
    register_claim(adaptation("nik22.roll.adaptation.example", Plant::reduced, false, true)) &&
    register_claim(adaptation("nik22.roll.adaptation", Plant::reduced, false, false)) &&
    register_claim(adaptation("nik22.roll.adaptation.corrected", Plant::reduced, true, false)) &&
    register_claim(adaptation("nik22.roll.adaptation.physical.example", Plant::physical, false, true)) &&
    register_claim(adaptation("nik22.roll.adaptation.physical", Plant::physical, false, false)) &&
    register_claim(adaptation("nik22.roll.adaptation.physical.corrected", Plant::physical, true, false));

}  // namespace
}  // namespace stabgeom::proofs::builtin::nik22_roll
