#include "aero/roll_channel.hpp"

#include <ginac/ginac.h>

#include <algorithm>
#include <mutex>
#include <sstream>

#include "aero/atmosphere.hpp"

namespace stabgeom::aero {
namespace {

Q dec(long num, long den) { return fraction(num, den); }

// a2..a4 of (1.9) from T_omega, T1, T2.
void actuator_part(std::vector<Q>& a, const Q& tw, const Q& t1, const Q& t2) {
  a[2] = tw + t1 + t2;
  a[3] = tw * t1 + tw * t2 + t1 * t2;
  a[4] = tw * t1 * t2;
}

}  // namespace

Aircraft il96() { return {Q(20000000), Q(350), dec(577, 10), dec(408, 1000), dec(2358, 10000)}; }

Aerodynamics aerodynamic_coefficients(const Aircraft& a, const Q& rho, const Q& v, const Q& inertia) {
  const Q q = rho * v * v / 2;
  const Q base = q * a.wing_area * a.chord / inertia;
  return {a.m_omega * base * a.chord / (2 * v), a.m_delta * base};
}

std::vector<Q> closed_loop(const Aerodynamics& c, const Q& k_gamma, const Q& k_omega, const Q& t1, const Q& t2) {
  using geom::Polynomial;
  const Polynomial s({Q(0), Q(1)});
  const Polynomial denominator = s * Polynomial({c.m_omega_bar, Q(1)}) * Polynomial({Q(1), t1}) * Polynomial({Q(1), t2});
  const Polynomial numerator = c.m_delta_bar * Polynomial({k_gamma, k_omega});
  const Polynomial p = (Q(1) / c.m_omega_bar) * (denominator + numerator);
  std::vector<Q> a(5);
  for (int k = 0; k <= 4; ++k) a[static_cast<std::size_t>(k)] = p[k];
  return a;
}

std::vector<Q> printed_coefficients(const Aircraft& a, const Q& rho, const Q& v, const Q& inertia, const Q& k_gamma,
                                    const Q& k_omega, const Q& t1, const Q& t2) {
  const Q ratio = Q(2) / a.chord * a.m_delta / a.m_omega * v;                                 // (1.6)
  const Q tw = Q(4) / (a.m_omega * a.wing_area * a.chord * a.chord) * inertia / (rho * v);  // (1.8)
  std::vector<Q> c(5);
  c[0] = ratio * k_gamma;
  c[1] = ratio * k_omega + 1;
  actuator_part(c, tw, t1, t2);
  return c;
}

const std::vector<SymbolicIdentity>& roll_identities() {
  static std::mutex lock;
  static std::vector<SymbolicIdentity> result;
  const std::lock_guard<std::mutex> guard(lock);
  if (!result.empty()) return result;
  using namespace GiNaC;
  const symbol s("s"), kg("k_gamma"), kw("k_omega"), t1("T1"), t2("T2"), rho("rho"), v("V"), jx("J"), area("S"),
      l("l"), mw("m_omega"), md("m_delta");
  const ex q = rho * pow(v, 2) / 2;
  const ex Mw = mw * q * area * l / jx * l / (2 * v);  // (1.2)
  const ex Md = md * q * area * l / jx;                // (1.3)
  // (1.1) and the numerator of 1 + L, normalised by its s^1 coefficient at zero gains.
  const ex open_loop = Md / (s + Mw) * (kw + kg / s) / (t1 * s + 1) / (t2 * s + 1);
  const ex closed = (1 + open_loop).normal();
  ex numerator = closed.numer().expand();
  const ex norm = numerator.subs(lst{kg == 0, kw == 0}).expand().coeff(s, 1);
  // (1.6), (1.8) and (1.9) as printed.
  const ex ratio = ex(2) / l * md / mw * v;
  const ex tw = ex(4) / (mw * area * pow(l, 2)) * jx / (rho * v);
  const ex printed[5] = {ratio * kg, ratio * kw + 1, tw + t1 + t2, tw * t1 + tw * t2 + t1 * t2, tw * t1 * t2};
  // GiNaC prints terms and factors in an order that depends on its hash values, which may
  // differ from run to run: print num / den as polynomials in a fixed order of symbols.
  const std::vector<symbol> order = {kg, kw, t1, t2, rho, v, jx, area, l, mw, md};
  auto polynomial_text = [&order](const ex& p) {
    std::vector<std::pair<std::vector<int>, std::string>> terms;
    const ex expanded = p.expand();
    const std::size_t n = is_a<add>(expanded) ? expanded.nops() : 1;
    for (std::size_t i = 0; i < n; ++i) {
      ex t = is_a<add>(expanded) ? expanded.op(i) : expanded;
      std::vector<int> exponents;
      std::string factors;
      for (const symbol& x : order) {
        const int d = t.degree(x);
        exponents.push_back(d);
        if (d == 0) continue;
        t = (t / pow(x, d)).normal();
        factors += "*" + x.get_name() + (d == 1 ? "" : "^" + std::to_string(d));
      }
      std::ostringstream c;
      c << t;  // a number now
      terms.push_back({exponents, (c.str() == "1" && !factors.empty() ? "" : c.str()) + factors});
    }
    std::sort(terms.begin(), terms.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
    std::string out;
    for (const auto& [e, t] : terms) out += (out.empty() ? "" : " + ") + (t[0] == '*' ? t.substr(1) : t);
    return out;
  };
  auto text = [&polynomial_text](const ex& e) {
    const ex n = e.normal();
    // The sign of num / den as normal() leaves it may follow GiNaC's order too: make the
    // leading term of den (in `order`) positive.
    const bool flip = polynomial_text(n.denom())[0] == '-';
    const std::string num = polynomial_text(flip ? ex(-n.numer()) : n.numer()),
                      den = polynomial_text(flip ? ex(-n.denom()) : n.denom());
    return den == "1" ? num : "(" + num + ") / (" + den + ")";
  };
  for (int k = 0; k <= 4; ++k) {
    const ex derived = (numerator.coeff(s, k) / norm).normal();
    result.push_back({"a" + std::to_string(k) + " (1.9)", text(derived), text(printed[k]),
                      (derived - printed[k]).normal().is_zero()});
  }
  result.push_back({"Md / Mw (1.6)", text((Md / Mw).normal()), text(ratio), (Md / Mw - ratio).normal().is_zero()});
  result.push_back({"T_omega = 1 / Mw (1.8)", text((1 / Mw).normal()), text(tw), (1 / Mw - tw).normal().is_zero()});
  return result;
}

Q reduced_t_omega(const FlightPoint& f) {
  return dec(40, 100) * f.jx / f.mach / y_rounded(f.h);
}

std::vector<Q> reduced_model(const FlightPoint& f, const Q& k_gamma, const Q& k_omega) {
  const Q c = dec(341, 100) * (1 - dec(14, 100) * f.h) * f.mach;
  std::vector<Q> a(5);
  a[0] = c * k_gamma;
  a[1] = c * k_omega + 1;
  actuator_part(a, reduced_t_omega(f), f.t1, f.t2);
  return a;
}

Aerodynamics physical_aerodynamics(const Aircraft& a, const FlightPoint& f) {
  const auto atm = standard_atmosphere_q(kHmax * f.h);
  return aerodynamic_coefficients(a, atm.density, f.mach * atm.speed_of_sound, f.jx * a.inertia_max);
}

std::vector<Q> physical_model(const Aircraft& a, const FlightPoint& f, const Q& k_gamma, const Q& k_omega) {
  return closed_loop(physical_aerodynamics(a, f), k_gamma, k_omega, f.t1, f.t2);
}

Q unfitted_t_omega(const FlightPoint& f) {
  return dec(40, 100) * f.jx / f.mach / (density_fit(f.h) * sound_fit(f.h));
}

Gains adaptation_gains(const FlightPoint& f, const AdaptationOptions& o) {
  Gains g;
  g.t_omega = o.fitted_denominator ? reduced_t_omega(f) : unfitted_t_omega(f);  // (4.4)
  g.c2 = g.t_omega + f.t1 + f.t2;                                               // (4.5)
  g.c3 = g.t_omega * f.t1 + g.t_omega * f.t2 + f.t1 * f.t2;
  g.c4 = g.t_omega * f.t1 * f.t2;
  g.omega = dec(44, 100) * g.c2 / g.c3;  // (4.6)
  g.k_gamma = o.gain_scale * dec(14, 100) * g.c2 * g.omega * g.omega / ((1 - dec(14, 100) * f.h) * f.mach);  // (4.7)
  g.k_omega = o.gain_scale * (2 * g.omega * (g.c2 - 4 * g.c4 * g.omega * g.omega) - 1) /
              (dec(341, 100) * (1 - o.kw_altitude * f.h) * f.mach);  // (4.8)
  return g;
}

ExampleConstants example_constants(const Aircraft& a) {
  ExampleConstants c;
  const Q& a_max = kSoundMax;
  const Q& rho_max = kRhoMax;
  c.b0_printed_formula = a_max / a.chord * a.m_delta / a.m_omega;  // (3.13)
  c.b0_from_1_9 = 2 * c.b0_printed_formula;                        // (1.9) with V = a_max (...) M
  c.b1_printed_formula = a.inertia_max / (dec(1042, 10) * a.m_omega * a.wing_area * a.chord * a.chord);  // (3.11)
  c.divisor_from_3_2 = rho_max * a_max / 4;  // (3.2) with rho = rho_max x_rho, V = a_max (...) M
  c.b1_from_3_2 = a.inertia_max / (c.divisor_from_3_2 * a.m_omega * a.wing_area * a.chord * a.chord);
  return c;
}

}  // namespace stabgeom::aero
