// nik23.stodola.corrected: Stodola's necessary condition, the evident correction of
// nik23.stodola (which is data: nik23_stodola.toml).
#include "proofs/catalogue/common.hpp"

namespace stabgeom::proofs::builtin {
namespace {

Claim corrected() {
  Claim c;
  c.id = "nik23.stodola.corrected";
  c.source = kSourceB1 + ", Appendix, \"Stodola criterion\" (corrected)";
  c.statement = "If a real polynomial with an > 0 is stable, all its coefficients are positive (Stodola's necessary condition).";
  c.reading = "The direction the appendix's history paragraph attributes to Stodola.";
  c.parameters = stable_space(1, 10);
  c.normalisation = "an = 1; stable polynomials drawn through their factors s + r and s^2 + b s + c (r, b, c > 0)";
  c.evaluate = [](const Point& p) {
    const int n = degree_of(p);
    const Coefficients a = from_factors(n, p, 1);
    Evaluation e;
    e.hypothesis = truth(is_stable(a));
    bool positive_all = true;
    for (const Q& q : a) positive_all = positive_all && sgn(q) > 0;
    e.conclusion = truth(positive_all);
    e.detail = "P = " + geom::to_string(polynomial(a));
    e.witnesses.push_back(polynomial_witness("the stable polynomial", a));
    plot_plane(e, a, 0, 1, true);
    return e;
  };
  c.proof =
      "A stable real polynomial with an = 1 is a product of factors s + r and s^2 + b s + c with r, b, c > 0 (its "
      "roots lie in the open left half-plane and come in conjugate pairs); a product of polynomials with positive "
      "coefficients has positive coefficients.";
  return c;
}

const bool registered = register_claim(corrected());

}  // namespace
}  // namespace stabgeom::proofs::builtin
