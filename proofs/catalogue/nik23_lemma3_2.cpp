// nik23.lemma3_2 (with Lemma 3.5) and Examples 2 and 3: the (a0, a1) region is non-empty
// iff the auxiliary polynomial P̂ of degree n - 2 is stable. Each "iff" is two claims.
#include "proofs/catalogue/common.hpp"

namespace stabgeom::proofs::builtin::nik23_lemma3_2 {
namespace {

struct Facts {
  Coefficients a, hat;
  bool nonempty = false, hat_stable = false;
  PlaneRegion region;
};

Facts facts(const Point& p, int max_n) {
  Facts f;
  f.a = perturbed_stable(p, max_n);
  f.hat = p_hat(f.a);
  f.region = plane_region(f.a, 0, 1, false);
  f.nonempty = !f.region.topology.empty;
  f.hat_stable = is_stable(f.hat);
  return f;
}

// The floating guide: a stable point of the (a0, a1) plane (the inner problem) against
// P̂'s rightmost root. Necessary direction: violated when the region is non-empty and P̂ is
// not stable; sufficient: the other way round.
double margin(const std::vector<double>& v, int max_n, bool necessary) {
  const std::vector<double> a = perturbed_stable(v, max_n);
  std::vector<double> hat;
  for (std::size_t k = 2; k < a.size(); ++k) hat.push_back(static_cast<double>((k - 2) / 2 + 1) * a[k]);
  const double region = best_stability_margin_a0a1(a), hat_root = max_real_part(hat);
  return necessary ? std::min(region, hat_root) : std::min(-hat_root, -region);
}

Evaluation base(const Facts& f) {
  Evaluation e;
  e.detail = describe(f.a) + ": the (a0, a1) region is " + (f.nonempty ? "non-empty" : "empty") + " (exact), P̂ = " +
             geom::to_string(polynomial(f.hat)) + " is " + (f.hat_stable ? "stable" : "not stable");
  e.witnesses.push_back(region_witness(f.region, f.a, 0, 1));
  plot_plane(e, f.a, 0, 1, false);
  e.witnesses.push_back(polynomial_witness("P̂", f.hat));
  return e;
}

const std::string kReading =
    "P̂(s) = (a2 + 2 a4 s^2 + 3 a6 s^4 + ...) + s (a3 + 2 a5 s^2 + 3 a7 s^4 + ...), as in Lemma 3.2 (Lemma 3.5 prints "
    "3 a7 s^3, read as s^4). Region emptiness is decided by the exact arrangement, P̂'s stability by exact "
    "Routh-Hurwitz.";

Claim lemma(bool necessary) {
  Claim c;
  c.id = necessary ? "nik23.lemma3_2.necessary" : "nik23.lemma3_2.sufficient";
  c.source = kSourceB1 + ", §3, Lemma 3.2, Lemma 3.5, Conclusions";
  c.statement = necessary ? "If the (a0, a1) region is non-empty, the auxiliary polynomial P̂ is stable."
                          : "If the auxiliary polynomial P̂ is stable, the (a0, a1) region is non-empty.";
  c.reading = kReading;
  c.parameters = perturbed_stable_space(3, 9);
  c.normalisation = "an = 1; a2..a(n-1) from a stable polynomial's factors, each times d_k in [1/2, 2]";
  c.evaluate = [necessary](const Point& p) {
    const Facts f = facts(p, 9);
    Evaluation e = base(f);
    e.hypothesis = truth(necessary ? f.nonempty : f.hat_stable);
    e.conclusion = truth(necessary ? f.hat_stable : f.nonempty);
    return e;
  };
  c.margin = [necessary](const std::vector<double>& v) { return margin(v, 9, necessary); };
  return c;
}

// Example 2 (n = 5): a2 < a3 a4 / a5; Example 3 (n = 6): a2 < (a3 / a5)(a4 - 3 a3 a6 / (4 a5)).
Claim example(int n, bool necessary) {
  const bool five = n == 5;
  Claim c;
  c.id = std::string(five ? "nik23.example2" : "nik23.example3") + (necessary ? ".necessary" : ".sufficient");
  c.source = kSourceB1 + (five ? ", §3, Example 2" : ", §3, Example 3");
  const std::string ineq = five ? "a2 < a3 a4 / a5" : "a2 < (a3 / a5)(a4 - 3 a3 a6 / (4 a5))";
  const std::string hat = five ? "a2 + a3 s + 2 a4 s^2 + 2 a5 s^3" : "a2 + a3 s + 2 a4 s^2 + 2 a5 s^3 + 3 a6 s^4";
  c.statement = "n = " + std::to_string(n) + (necessary ? ": if the (a0, a1) region is non-empty, then " + ineq
                                                        : ": if " + ineq + ", the (a0, a1) region is non-empty") +
                " (P̂ = " + hat + " stable).";
  c.reading = kReading + " The printed P̂ is compared with the definition at every instance.";
  c.parameters = perturbed_stable_space(n, n);
  c.normalisation = "an = 1; a2..a(n-1) from a stable polynomial's factors, each times d_k in [1/2, 2]";
  c.evaluate = [n, five, necessary, hat](const Point& p) {
    const Facts f = facts(p, n);
    Evaluation e = base(f);
    const auto& a = f.a;
    const Coefficients printed = five ? Coefficients{a[2], a[3], 2 * a[4], 2 * a[5]}
                                      : Coefficients{a[2], a[3], 2 * a[4], 2 * a[5], 3 * a[6]};
    e.formulas.push_back({"P̂", hat, geom::to_string(polynomial(f.hat)), printed == f.hat});
    const bool holds = five ? a[2] < a[3] * a[4] / a[5] : a[2] < a[3] / a[5] * (a[4] - 3 * a[3] * a[6] / (4 * a[5]));
    e.hypothesis = truth(necessary ? f.nonempty : holds);
    e.conclusion = truth((necessary ? holds : f.nonempty) && printed == f.hat);
    return e;
  };
  c.margin = [n, necessary](const std::vector<double>& v) { return margin(v, n, necessary); };
  // The equality case of the printed inequality, reached by the scale d2 of a2.
  const std::size_t d2 = 2 + 2 * static_cast<std::size_t>(n / 2);
  c.boundaries.push_back({five ? "a2 = a3 a4 / a5" : "a2 = (a3 / a5)(a4 - 3 a3 a6 / (4 a5))",
                          [n, five, d2, ps = c.parameters](const Point& p) -> std::optional<Point> {
                            const Coefficients a = perturbed_stable(p, n);
                            const Q target = five ? Q(a[3] * a[4] / a[5])
                                                  : Q(a[3] / a[5] * (a[4] - 3 * a[3] * a[6] / (4 * a[5])));
                            if (sgn(target) <= 0) return std::nullopt;
                            return with_parameter(ps, p, d2, Q(target / a[2] * p[d2]));
                          }});
  return c;
}

const bool registered = register_claim(lemma(true)) && register_claim(lemma(false)) &&
                        register_claim(example(5, true)) && register_claim(example(5, false)) &&
                        register_claim(example(6, true)) && register_claim(example(6, false));

}  // namespace
}  // namespace stabgeom::proofs::builtin::nik23_lemma3_2
