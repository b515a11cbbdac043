// The phase and Hermite-Biehler claims of source B1, §3: nik23.ineq3_8, nik23.lemma3_11,
// nik23.hb-phase and nik23.thm3_3.
#include "proofs/catalogue/common.hpp"

#include "geom/roots.hpp"

#include <algorithm>
#include <cmath>

namespace stabgeom::proofs::builtin::nik23_phase {
namespace {

using geom::Polynomial;

// f g' - f' g, the numerator of (arctan(g / f))'.
Polynomial wronskian(const Polynomial& f, const Polynomial& g) { return g.derivative() * f - g * f.derivative(); }

int distinct_positive_roots(const Polynomial& p) {
  return p.degree() <= 0 ? 0 : static_cast<int>(geom::isolate_positive_roots(p, fraction(1, 1 << 10)).size());
}

// w > 0 at every x > 0 (and at 0 when `at_zero`): no positive root and positive at 1.
bool positive_on_half_line(const Polynomial& w, bool at_zero) {
  if (w.is_zero()) return false;
  if (at_zero && w.sign_at(Q(0)) <= 0) return false;
  return distinct_positive_roots(w) == 0 && w.sign_at(Q(1)) > 0;
}

// Every positive root of p has even multiplicity: p keeps its sign on (0, inf).
bool no_sign_change(const Polynomial& p) {
  if (p.degree() <= 0) return true;
  for (const auto& [lo, hi] : geom::isolate_positive_roots(p, fraction(1, 1 << 10))) {
    int m = 0;
    for (Polynomial q = p; !q.is_zero(); q = q.derivative()) {
      const Polynomial g = geom::gcd(q, p);
      const bool root = lo == hi ? q.sign_at(lo) == 0 : (g.degree() > 0 && geom::count_real_roots(g, lo, hi) > 0);
      if (!root) break;
      ++m;
    }
    if (m % 2 == 1) return false;
  }
  return true;
}

// The P̂ claims draw from the space of nik23.lemma3_2: stable a2..an, each times d_k.
const int kHatMaxDegree = 9;

// Floating views for the margins: P̂, Û = -U' and V̂ = -V'.
std::vector<double> p_hat_floating(const std::vector<double>& a) {
  std::vector<double> h;
  for (std::size_t j = 0; j + 2 < a.size(); ++j) h.push_back(static_cast<double>(j / 2 + 1) * a[j + 2]);
  return h;
}
FloatPoly minus_derivative(const FloatPoly& p) {
  FloatPoly d = derivative(p);
  for (double& c : d) c = -c;
  return d;
}

Claim ineq(bool necessary) {
  Claim c;
  c.id = necessary ? "nik23.ineq3_8.necessary" : "nik23.ineq3_8.sufficient";
  c.source = kSourceB1 + ", §3, Lemma 3.5 item 3, eq. (3.8)-(3.9)";
  c.statement = necessary ? "If P̂ is stable, V̂'(x) Û(x) - V̂(x) Û'(x) > 0."
                          : "If V̂'(x) Û(x) - V̂(x) Û'(x) > 0, P̂ is stable.";
  c.reading = "Û = a2 - 2 a4 x + 3 a6 x^2 - ..., V̂ = a3 - 2 a5 x + 3 a7 x^2 - ... (3.9); (3.8) is read as holding "
              "for every x = Omega >= 0, decided exactly (Sturm sequences). Items 2 and 3 of Lemma 3.5; items 1 and 2 "
              "are nik23.lemma3_2.";
  if (necessary) {
    // Û and V̂ are P̂'s own Hermite-Biehler pair: P̂(s) = E'(s^2) + s O'(s^2), so P̂(j w) = Û(w^2) + j w V̂(w^2).
    c.reading += " At every degree: P̂(s) = E'(s^2) + s O'(s^2) (E, O the even and odd parts of P, in s^2), so "
                 "P̂(j omega) = Û(omega^2) + j omega V̂(omega^2) and V̂'Û - V̂Û' is P̂'s own V'U - VU'; P̂ has degree "
                 "n - 2 >= 2, so nik23.hb-phase.monotone.every-n gives it > 0 at every x > 0, and at x = 0 it is "
                 "h1 h2 - h0 h3 (h0, h1, ... the coefficients of P̂ from below), the second Hurwitz determinant of "
                 "s^(n - 2) P̂(1/s), which is stable with P̂, so positive (h1 h2 > 0 where n - 2 = 2); "
                 "so a degree that no proof covers is argued through that claim.";
    c.forms = {{"nik23.hb-phase.monotone.every-n", {}, 4}};  // and .fixed-degree, by the naming
  }
  c.parameters = perturbed_stable_space(4, kHatMaxDegree);
  c.normalisation = "an = 1; a2..a(n-1) from a stable polynomial's factors, each times d_k in [1/2, 2]";
  c.evaluate = [necessary](const Point& p) {
    const Coefficients a = perturbed_stable(p, kHatMaxDegree);
    const Coefficients hat = p_hat(a);
    const Polynomial uh = Q(-1) * hermite_biehler(a, 0).derivative(), vh = Q(-1) * hermite_biehler(a, 1).derivative();
    const Polynomial w = wronskian(uh, vh);
    const bool stable = is_stable(hat), positive = positive_on_half_line(w, true);
    Evaluation e;
    e.hypothesis = truth(necessary ? stable : positive);
    e.conclusion = truth(necessary ? positive : stable);
    e.detail = describe(a) + ": P̂ is " + (stable ? "stable" : "not stable") + "; V̂'Û - V̂Û' = " +
               geom::to_string(w, "x") + (positive ? " > 0" : " is not > 0") + " on [0, inf)";
    e.witnesses.push_back(polynomial_witness("P̂", hat));
    plot_plane(e, a, 0, 1, false);
    return e;
  };
  // The relative Wronskian of (Û, V̂) on [0, inf) against P̂'s rightmost root.
  c.margin = [necessary](const std::vector<double>& v) {
    const std::vector<double> a = perturbed_stable(v, kHatMaxDegree);
    const double w = min_relative_wronskian(minus_derivative(hermite_biehler(a, 0)),
                                            minus_derivative(hermite_biehler(a, 1)), true);
    const double root = max_real_part(p_hat_floating(a));
    return necessary ? std::min(-root, -w) : std::min(w, root);
  };
  return c;
}

Claim lemma3_11() {
  Claim c;
  c.id = "nik23.lemma3_11";
  c.source = kSourceB1 + ", §3, Lemma 3.11, eq. (3.12)-(3.18)";
  c.statement = "If P̂ is stable, the D-curve a0 = f(a1) is concave (convex upward) for x in (0, x1), (x2, x3), ... and "
                "convex for x in (x1, x2), (x3, x4), ..., where x1 < x2 < ... are the roots of da1/dx = 0.";
  c.reading =
      "On the (a0, a1) D-curve, f''(a1) = N / (da1/dx)^3 with N = a1' a0'' - a0' a1'' = V̂ Û' - Û V̂'. Since V̂(0) = a3 > 0 "
      "changes sign at each of its roots, the printed pattern holds iff N keeps the sign -1 on (0, inf) (zeros of even "
      "multiplicity allowed); decided exactly. At every degree: N = -(V̂'Û - V̂Û'), which is P̂'s own V'U - VU' "
      "(P̂(j omega) = Û(omega^2) + j omega V̂(omega^2), nik23.ineq3_8.necessary), so nik23.hb-phase.monotone.every-n "
      "(P̂ of degree n - 2 >= 2) gives N < 0 at every x > 0, hence N != 0 and N <= 0 on [0, inf); so a degree that no "
      "proof covers is argued through that claim.";
  c.forms = {{"nik23.hb-phase.monotone.every-n", {}, 4}};  // and .fixed-degree, by the naming
  c.parameters = perturbed_stable_space(4, kHatMaxDegree);
  c.normalisation = "an = 1; a2..a(n-1) from a stable polynomial's factors, each times d_k in [1/2, 2]";
  c.evaluate = [](const Point& p) {
    const Coefficients a = perturbed_stable(p, kHatMaxDegree);
    const Polynomial uh = Q(-1) * hermite_biehler(a, 0).derivative(), vh = Q(-1) * hermite_biehler(a, 1).derivative();
    // a0' = Û, a1' = V̂ on the curve a0 = a2 x - a4 x^2 + ..., a1 = a3 x - a5 x^2 + ...
    const Polynomial n = vh * uh.derivative() - uh * vh.derivative();
    Evaluation e;
    e.hypothesis = truth(is_stable(p_hat(a)));
    const bool holds = !n.is_zero() && no_sign_change(n) && n.sign_at(Q(1)) <= 0 &&
                       (n.sign_at(Q(1)) < 0 || n.sign_at(fraction(1, 2)) < 0);
    e.conclusion = truth(holds);
    e.detail = describe(a) + ": N = " + geom::to_string(n, "x") + (holds ? " <= 0" : " changes sign or is positive") +
               " on (0, inf)";
    e.witnesses.push_back({"the (a0, a1) D-curve", "", plane_command("curve", a, 0, 1)});
    plot_plane(e, a, 0, 1, false);
    return e;
  };
  // N = -(V̂'Û - V̂Û'): violated where P̂ is stable and the Wronskian dips below 0.
  c.margin = [](const std::vector<double>& v) {
    const std::vector<double> a = perturbed_stable(v, kHatMaxDegree);
    const double w = min_relative_wronskian(minus_derivative(hermite_biehler(a, 0)),
                                            minus_derivative(hermite_biehler(a, 1)), false);
    return std::min(-max_real_part(p_hat_floating(a)), -w);
  };
  return c;
}

// ---- Hermite-Biehler and the phase, for stable polynomials ----

std::vector<Parameter> stable_space(int min_n, int max_n, bool flip) {
  std::vector<Parameter> ps = builtin::stable_space(min_n, max_n);
  if (flip) ps.push_back({"flip", Q(0), Q(1), false, true});
  return ps;
}

struct Phase {
  Coefficients a;
  Polynomial u, v, w;
  int roots_u = 0, roots_v = 0;
  bool monotone = false, real_rooted = false, interlacing = false;
};

// Interlacing of the positive roots of U and V, starting with U.
bool interlace_starting_with_u(const Polynomial& u, const Polynomial& v) {
  const auto labels = merged_positive_roots(u, v);
  if (!labels) return false;
  for (std::size_t i = 0; i < labels->size(); ++i)
    if ((*labels)[i] != static_cast<int>(i % 2)) return false;
  return true;
}

Phase phase_of(const Coefficients& a) {
  Phase f;
  f.a = a;
  f.u = hermite_biehler(a, 0);
  f.v = hermite_biehler(a, 1);
  f.w = wronskian(f.u, f.v);
  f.roots_u = distinct_positive_roots(f.u);
  f.roots_v = distinct_positive_roots(f.v);
  f.monotone = positive_on_half_line(f.w, false);
  f.real_rooted = f.roots_u == std::max(f.u.degree(), 0) && f.roots_v == std::max(f.v.degree(), 0) &&
                  geom::gcd(f.u, f.u.derivative()).degree() <= 0 && geom::gcd(f.v, f.v.derivative()).degree() <= 0;
  f.interlacing = f.real_rooted && interlace_starting_with_u(f.u, f.v);
  return f;
}

Coefficients drawn(const Point& p, bool flip) {
  Coefficients a = from_factors(degree_of(p), p, 1);
  if (flip && p.values.back() == 1)
    for (std::size_t k = 1; k < a.size(); k += 2) a[k] = -a[k];  // P(-s) up to sign: U kept, V negated
  return a;
}

std::string phase_detail(const Phase& f) {
  return describe(f.a) + ": U has " + std::to_string(f.roots_u) + " of " + std::to_string(f.u.degree()) +
         " roots positive, V " + std::to_string(f.roots_v) + " of " + std::to_string(std::max(f.v.degree(), 0)) +
         "; interlacing " + (f.interlacing ? "yes" : "no") + "; arg(U + jV) " +
         (f.monotone ? "increasing" : "not increasing") + " on (0, inf)";
}

Claim hb_phase(int part) {
  static const char* const ids[] = {"nik23.hb-phase.monotone", "nik23.hb-phase.range", "nik23.hb-phase.range.corrected"};
  Claim c;
  c.id = ids[part];
  c.source = kSourceB1 + ", §3, Stage 2";
  c.statement =
      part == 0 ? "For stable P, the argument of the Hermite-Biehler curve U(x) + jV(x) is defined and increases "
                  "monotonically."
      : part == 1 ? "For stable P, the argument of U(x) + jV(x) goes from arctan(a1/a0) to pi(n-1)/2."
                  : "For stable P, the argument of U(x) + jV(x) increases from arctan(a1/a0) through n - 1 axis "
                    "crossings (the last at pi(n-1)/2) towards n pi/2 (n even) or (n-1) pi/2 + arctan(an/a(n-1)) (n odd).";
  c.reading =
      "x = Omega in [0, inf). Monotone: (V'U - VU') > 0 on (0, inf), exactly. Range: with the argument increasing and "
      "starting in the open first quadrant, each positive root of U or V is one axis crossing; past the last root, at a "
      "rational x beyond every root, the point (U, V) lies inside the quadrant after k crossings, where the argument "
      "exceeds k pi/2.";
  if (part == 0)
    c.reading += " The monotone argument at every degree n >= 2, by the phase rate of a stable P's factors and the chain "
                 "rule at x = omega^2, is nik23.hb-phase.monotone.every-n (its chain-rule step and the phase-rate lemmas it "
                 "uses, nik23.hb-phase.rate.every-n, proved; the factorisation, the induction and the product and chain "
                 "rules argued), so a degree that no proof covers is argued through it.";
  if (part == 0) c.forms = {{"nik23.hb-phase.monotone.every-n", {}, 2}};  // and .fixed-degree, by the naming
  c.parameters = stable_space(2, 10, false);
  c.normalisation = "an = 1; stable polynomials drawn through their factors";
  c.evaluate = [part](const Point& p) {
    const Phase f = phase_of(drawn(p, false));
    Evaluation e;
    e.hypothesis = truth(is_stable(f.a));
    const int n = static_cast<int>(f.a.size()) - 1;
    const int crossings = f.roots_u + f.roots_v;
    if (part == 0) e.conclusion = truth(f.monotone);
    // Increasing through k = n - 1 crossings ends strictly above (n - 1) pi / 2.
    if (part == 1) e.conclusion = f.monotone ? truth(crossings < n - 1) : Truth::unknown;
    if (part == 2) e.conclusion = truth(f.monotone && crossings == n - 1);
    e.detail = phase_detail(f) + "; " + std::to_string(crossings) + " axis crossing(s), so beyond the last root the "
               "argument lies in (" + std::to_string(crossings) + " pi/2, " + std::to_string(crossings + 1) + " pi/2)";
    e.witnesses.push_back(polynomial_witness("the stable polynomial", f.a));
    plot_plane(e, f.a, 0, 1, true);
    return e;
  };
  if (part == 0)
    c.margin = [](const std::vector<double>& v) {
      const std::vector<double> a = from_factors(static_cast<int>(v[0]), v, 1);
      return -min_relative_wronskian(hermite_biehler(a, 0), hermite_biehler(a, 1), false);
    };
  if (part == 1) {
    c.corrected_by = "nik23.hb-phase.range.corrected";
    c.fails_where = "for every stable P: after its n - 1 axis crossings the argument keeps increasing beyond pi(n-1)/2";
  }
  if (part == 2)
    c.proof = "By the Hermite-Biehler theorem U and V of a stable P have floor(n/2) and floor((n-1)/2) simple positive "
              "interlacing roots, so the curve crosses the axes n - 1 times; as x -> inf, (U, V) ~ (lead U x^deg U, lead V "
              "x^deg V), whose direction is the real axis (n even: angle n pi/2) or angle (n-1) pi/2 + arctan(an/a(n-1)) "
              "(n odd). Monotonicity is checked exactly per instance.";
  return c;
}

Claim thm3_3(int part) {
  static const char* const ids[] = {"nik23.thm3_3.hb.necessary", "nik23.thm3_3.hb.sufficient",
                                    "nik23.thm3_3.hb.corrected", "nik23.thm3_3.phase"};
  Claim c;
  c.id = ids[part];
  c.source = kSourceB1 + ", §3, Theorem 3.3";
  const std::string hb = "U(x) and V(x) have only positive real roots, interlacing (0 < x1 < x2 < ..., U(x1) = U(x3) = "
                         "... = 0, V(x2) = ... = 0), and U(0) > 0";
  c.statement = part == 0   ? "If P is stable, then " + hb + "."
                : part == 1 ? "If " + hb + ", then P is stable (condition 4 as printed)."
                : part == 2 ? "If " + hb + " and V(0) = a1 > 0, then P is stable."
                            : "If P is stable, arg P(j omega) is defined and increases monotonically from 0 to n pi/2.";
  c.reading = "Roots counted as distinct, simple and positive; interlacing exactly by root isolation. Condition 4 as "
              "printed does not ask for V(0) > 0; instances with the odd coefficients negated (flip = 1: U kept, V "
              "negated) test exactly that.";
  // At every degree: arg P(j omega) increases strictly (nik23.thm3_3.phase.every-n's lemmas), from 0 (a0 > 0) to
  // n pi/2 (pi/2 per linear factor, pi per quadratic one), so it passes each k pi/2, 0 < k < n, exactly once.
  if (part == 0 || part == 3) {
    c.reading += " At every degree: the argument of P(j omega) increases strictly on omega > 0, by the factors of a stable "
                 "P (nik23.thm3_3.phase.every-n, its lemmas proved), from 0 at omega = 0 (P(0) = a0 > 0) towards n pi/2 "
                 "(pi/2 per linear factor, pi per quadratic one, their limits), so it passes each k pi/2, 0 < k < n, "
                 "exactly once: n - 1 axis crossings";
    c.reading += part == 3 ? "."
                           : ", alternately roots of u = U(omega^2) (k odd, the first) and of v = omega V(omega^2) (k even), "
                             "each simple (u v' - v u' > 0 there), so U's floor(n/2) and V's floor((n - 1)/2) roots are "
                             "all real, simple, positive and interlaced from a root of U, and U(0) = a0 > 0.";
    c.reading += " The induction, the limits and the crossings are the argument in words, so a degree that no proof "
                 "covers is argued through that claim.";
    c.forms = {{"nik23.thm3_3.phase.every-n", {}, 2}};  // and .fixed-degree, by the naming
  }
  c.parameters = stable_space(2, 9, part == 1 || part == 2);
  c.normalisation = "an = 1; stable polynomials drawn through their factors, optionally with the odd coefficients negated";
  c.evaluate = [part](const Point& p) {
    const Coefficients a = drawn(p, part == 1 || part == 2);
    const Phase f = phase_of(a);
    const bool hb4 = f.interlacing && f.u.sign_at(Q(0)) > 0;
    const bool stable = is_stable(a);
    Evaluation e;
    e.detail = phase_detail(f) + "; P is " + (stable ? "stable" : "not stable");
    if (part == 0) {
      e.hypothesis = truth(stable);
      e.conclusion = truth(hb4);
    } else if (part == 1 || part == 2) {
      e.hypothesis = truth(hb4 && (part == 1 || sgn(a[1]) > 0));
      e.conclusion = truth(stable);
    } else {
      // The Mikhailov curve u(w) + j v(w), u = U(w^2), v = w V(w^2): increasing phase on
      // (0, inf) and n - 1 axis crossings, then the limit direction j^n.
      std::vector<Q> uc(a.size()), vc(a.size());
      for (std::size_t k = 0; k < a.size(); ++k) {
        const Q sgn_k = (k / 2) % 2 == 0 ? Q(1) : Q(-1);
        (k % 2 == 0 ? uc : vc)[k] = sgn_k * a[k];
      }
      const Polynomial u(uc), v(vc), w = wronskian(u, v);
      const Polynomial v_over_w = v.degree() > 0 ? geom::exact_quotient(v, Polynomial({Q(0), Q(1)})) : Polynomial();
      const int crossings = distinct_positive_roots(u) + distinct_positive_roots(v_over_w);
      e.hypothesis = truth(stable);
      e.conclusion = truth(positive_on_half_line(w, false) && crossings == static_cast<int>(a.size()) - 2);
      e.detail += "; the Mikhailov curve crosses the axes " + std::to_string(crossings) + " time(s) for omega > 0";
    }
    e.witnesses.push_back(polynomial_witness("P", a));
    plot_plane(e, a, 0, 1, true);
    return e;
  };
  c.margin = [part](const std::vector<double>& v) {
    std::vector<double> a = from_factors(static_cast<int>(v[0]), v, 1);
    if ((part == 1 || part == 2) && v.back() >= 1)
      for (std::size_t k = 1; k < a.size(); k += 2) a[k] = -a[k];
    const double scale = *std::max_element(a.begin(), a.end(), [](double x, double y) { return std::abs(x) < std::abs(y); });
    const double conditions = std::min(hermite_biehler(a, 0)[0] / std::abs(scale),
                                       interlacing_margin(hermite_biehler(a, 0), hermite_biehler(a, 1)));
    if (part == 0) return std::min(-max_real_part(a), -conditions);
    if (part == 1) return std::min(conditions, max_real_part(a));
    if (part == 2) return std::min({conditions, a[1] / std::abs(scale), max_real_part(a)});
    // The Mikhailov curve u(w) + j v(w): its argument must increase on (0, inf).
    FloatPoly u(a.size(), 0.0), w(a.size(), 0.0);
    for (std::size_t k = 0; k < a.size(); ++k) (k % 2 == 0 ? u : w)[k] = ((k / 2) % 2 == 0 ? 1 : -1) * a[k];
    return std::min(-max_real_part(a), -min_relative_wronskian(u, w, false));
  };
  if (part == 1) {
    c.corrected_by = "nik23.thm3_3.hb.corrected";
    c.fails_where = "where V(0) = a1 < 0, e.g. P(-s) for a stable P: U and V keep their roots, and P is anti-stable";
  }
  return c;
}

const bool registered = register_claim(ineq(true)) && register_claim(ineq(false)) && register_claim(lemma3_11()) &&
                        register_claim(hb_phase(0)) && register_claim(hb_phase(1)) && register_claim(hb_phase(2)) &&
                        register_claim(thm3_3(0)) && register_claim(thm3_3(1)) && register_claim(thm3_3(2)) &&
                        register_claim(thm3_3(3));

}  // namespace
}  // namespace stabgeom::proofs::builtin::nik23_phase
