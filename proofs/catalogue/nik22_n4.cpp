// nik22.n4.parabola and nik22.n4.lemma1: the n = 4 (a0, a1) D-curve.
#include "proofs/catalogue/common.hpp"

namespace stabgeom::proofs::builtin::nik22_n4 {
namespace {

std::vector<Parameter> space() {
  return {positive("a2", 1, 16, 16), positive("a3", 1, 16, 16), fixed("a4", Q(1))};
}

Coefficients coefficients(const Point& p) { return {Q(0), Q(0), p[0], p[1], p[2]}; }

FormulaCheck formula(const std::string& name, const std::string& printed, const Q& printed_value, const Q& computed) {
  return {name, printed + " = " + to_string(printed_value), to_string(computed), printed_value == computed};
}

Claim parabola() {
  Claim c;
  c.id = "nik22.n4.parabola";
  c.source = kSourceA + ", §2";
  c.statement =
      "n = 4: the D-curve a1 = a3 x, a0 = a2 x - a4 x^2 is a downward parabola with vertex M1 (a1 = a2 a3 / (2 a4), "
      "a0 = a2^2 / (4 a4)); it meets the a1 axis at O and at M2; its slope da0/da1 is a2/a3 at O and -a2/a3 at M2.";
  c.reading =
      "The text prints a1(M2) = a2 a3 / a, with the last letter lost; read as a2 a3 / a4, the other root of a0(x) = 0. "
      "Every value is computed from the exact D-decomposition, not from the printed curve.";
  c.parameters = space();
  c.normalisation = "a4 = 1 (the scaling fixes one more; a3 kept free to show the formulas)";
  c.evaluate = [](const Point& p) {
    const Coefficients a = coefficients(p);
    const auto dd = geom::decompose(geom::Section::coefficient_plane(a, 0, 1));
    Evaluation e;
    // a0(x) = n1 / d and a1(x) = n2 / d with d constant here.
    if (!dd.has_curve() || dd.d.degree() != 0) {
      e.conclusion = Truth::no;
      e.detail = "the D-curve is not polynomial";
      return e;
    }
    const geom::Polynomial X = Q(1 / dd.d[0]) * dd.n1, Y = Q(1 / dd.d[0]) * dd.n2;
    const Q &a2 = a[2], &a3 = a[3], &a4 = a[4];
    const bool shape = X.degree() == 2 && Y.degree() == 1 && sgn(X[2]) < 0 && sgn(X[0]) == 0 && sgn(Y[0]) == 0;
    e.formulas.push_back({"D-curve", "a1 = a3 x, a0 = a2 x - a4 x^2",
                          "a1 = " + geom::to_string(Y, "x") + ", a0 = " + geom::to_string(X, "x"),
                          Y == geom::Polynomial({Q(0), a3}) && X == geom::Polynomial({Q(0), a2, Q(-a4)})});
    if (!shape) {
      e.conclusion = Truth::no;
      e.detail = "a0(x) is not a downward quadratic through O";
      return e;
    }
    // a0 as a function of a1 is quadratic with leading coefficient X[2] / Y[1]^2 < 0: a
    // downward parabola; its vertex is where da0/dx = 0, its second a1-axis point the
    // other root of a0(x).
    const Q x_m1 = -X[1] / (2 * X[2]), x_m2 = -X[1] / X[2];
    auto slope = [&](const Q& x) -> Q { return X.derivative().evaluate(x) / Y.derivative().evaluate(x); };
    e.formulas.push_back(formula("a1(M1)", "a2 a3 / (2 a4)", a2 * a3 / (2 * a4), Y.evaluate(x_m1)));
    e.formulas.push_back(formula("a0(M1)", "a2^2 / (4 a4)", a2 * a2 / (4 * a4), X.evaluate(x_m1)));
    e.formulas.push_back(formula("a1(M2)", "a2 a3 / a4 (read)", a2 * a3 / a4, Y.evaluate(x_m2)));
    e.formulas.push_back(formula("slope at O", "a2 / a3", a2 / a3, slope(Q(0))));
    e.formulas.push_back(formula("slope at M2", "-a2 / a3", -a2 / a3, slope(x_m2)));
    bool all = true;
    for (const auto& f : e.formulas) all = all && f.equal;
    e.conclusion = truth(all);
    e.detail = all ? "every printed formula equals the exact value" : "a printed formula differs from the exact value";
    e.witnesses.push_back({"the D-curve", "", plane_command("curve", a, 0, 1)});
    plot_plane(e, a, 0, 1, false);
    return e;
  };
  c.proof =
      "a0 = (a2 / a3) a1 - (a4 / a3^2) a1^2 on the curve; vertex at a1 = a2 a3 / (2 a4), a0 = a2^2 / (4 a4); a0 = 0 "
      "at a1 = 0 and a1 = a2 a3 / a4; da0/da1 = a2 / a3 - 2 a4 a1 / a3^2 is a2 / a3 at a1 = 0 and -a2 / a3 at "
      "a1 = a2 a3 / a4.";
  return c;
}

Claim lemma1() {
  Claim c;
  c.id = "nik22.n4.lemma1";
  c.source = kSourceA + ", §2, Lemma 1";
  c.statement = "n = 4: the D-curve of the (a0, a1) plane does not self-intersect.";
  c.reading = "The curve a1 = a3 x, a0 = a2 x - a4 x^2 for x > 0.";
  c.parameters = space();
  c.normalisation = "a4 = 1";
  c.evaluate = [](const Point& p) {
    const Coefficients a = coefficients(p);
    const auto si = plane_self_intersections(a, 0, 1);
    Evaluation e;
    e.conclusion = truth(!si.overlap && si.points.empty());
    e.detail = std::to_string(si.points.size()) + " double point(s)" + (si.overlap ? ", retraces itself" : "") +
               " (exact)";
    e.witnesses.push_back({"the D-curve", "", plane_command("curve", a, 0, 1)});
    plot_plane(e, a, 0, 1, false);
    return e;
  };
  c.proof = "a1 = a3 x is strictly increasing in x (a3 > 0), so distinct x give distinct points.";
  return c;
}

const bool registered = register_claim(parabola()) && register_claim(lemma1());

}  // namespace
}  // namespace stabgeom::proofs::builtin::nik22_n4
