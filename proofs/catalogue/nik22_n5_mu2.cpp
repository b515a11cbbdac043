// nik22.n5.mu2: mu2 = a2 a5 / (a3 a4) < 1 is necessary for stability when n = 5.
#include "proofs/catalogue/common.hpp"

namespace stabgeom::proofs::builtin {
namespace {

Claim make() {
  Claim c;
  c.id = "nik22.n5.mu2";
  c.source = kSourceA + ", §3";
  c.statement = "n = 5: mu2 = a2 a5 / (a3 a4) < 1 is a necessary condition of stability.";
  c.reading = "For every stable P of degree 5: a2 a5 < a3 a4.";
  add_factor_parameters(c.parameters, 5);
  c.normalisation = "a5 = 1; stable quintics drawn through their factors (s + r)(s^2 + b1 s + c1)(s^2 + b2 s + c2)";
  c.evaluate = [](const Point& p) {
    const Coefficients a = from_factors(5, p, 0);
    Evaluation e;
    e.hypothesis = truth(is_stable(a));
    const Q mu2 = a[2] * a[5] / (a[3] * a[4]);
    e.conclusion = truth(mu2 < 1);
    e.detail = "mu2 = " + to_string(mu2) + " for " + describe(a);
    e.witnesses.push_back(polynomial_witness("the stable quintic", a));
    plot_plane(e, a, 0, 1, true);
    return e;
  };
  c.margin = [](const std::vector<double>& a) { return a[2] * a[5] / (a[3] * a[4]) - 1; };
  c.proof =
      "Every Hurwitz determinant of a stable polynomial is positive; for n = 5, Delta2 = a4 a3 - a5 a2 > 0, and "
      "mu2 < 1 is Delta2 > 0 divided by a3 a4 > 0.";
  return c;
}

const bool registered = register_claim(make());

}  // namespace
}  // namespace stabgeom::proofs::builtin
