// nik23.stodola: "a linear system is stable if all coefficients of its characteristic
// polynomial are positive" (Appendix, as printed), and its evident correction.
#include "proofs/catalogue/common.hpp"

namespace stabgeom::proofs::builtin {
namespace {

Claim printed() {
  Claim c;
  c.id = "nik23.stodola";
  c.source = kSourceB1 + ", Appendix, \"Stodola criterion\"";
  c.statement = "A linear system is stable if all coefficients of its characteristic polynomial are positive.";
  c.reading =
      "As printed the condition is called sufficient. The same appendix says that Stodola proved a necessary "
      "condition (1892); the printed sentence is checked as it stands, with the correction as its own claim.";
  c.parameters.push_back({"n", Q(1), Q(8), false, true});
  for (int k = 0; k < 8; ++k) c.parameters.push_back(positive("a" + std::to_string(k), 1, 16, 16));
  c.normalisation = "an = 1 (scaling by c > 0); the other coefficients in [1/16, 16], log-uniform";
  c.evaluate = [](const Point& p) {
    const int n = degree_of(p);
    Coefficients a;
    for (int k = 0; k < n; ++k) a.push_back(p[1 + static_cast<std::size_t>(k)]);
    a.push_back(Q(1));
    Evaluation e;
    bool positive_all = true;
    for (const Q& q : a) positive_all = positive_all && sgn(q) > 0;
    e.hypothesis = truth(positive_all);
    e.conclusion = truth(is_stable(a));
    e.detail = "n = " + std::to_string(n) + ", P = " + geom::to_string(polynomial(a)) + " is " +
               (e.conclusion == Truth::yes ? "stable" : "not stable") + " (exact Routh-Hurwitz)";
    e.witnesses.push_back(polynomial_witness("the characteristic polynomial", a));
    plot_plane(e, a, 0, 1, true);
    return e;
  };
  c.corrected_by = "nik23.stodola.corrected";
  // The rightmost root: positive when P is unstable (the hypothesis always holds here).
  c.margin = [](const std::vector<double>& v) {
    const int n = static_cast<int>(v[0]);
    std::vector<double> a(v.begin() + 1, v.begin() + 1 + n);
    a.push_back(1.0);
    return max_real_part(a);
  };
  c.fails_where = "for every n >= 3 (for n = 3 wherever a0 a3 >= a1 a2); it holds for n <= 2";
  return c;
}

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

const bool registered = register_claim(printed()) && register_claim(corrected());

}  // namespace
}  // namespace stabgeom::proofs::builtin
