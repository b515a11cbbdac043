// nik22.n3.region: the n = 3 (a0, a1) region is 0 < a0 < a1 a2 / a3 (with a1 > 0).
#include "proofs/catalogue/common.hpp"

namespace stabgeom::proofs::builtin::nik22_n3_region {
namespace {

Claim make() {
  Claim c;
  c.id = "nik22.n3.region";
  c.source = kSourceA + ", §2, Fig. 2";
  c.statement =
      "n = 3: the D-curve is a1 = a3 x, a0 = a2 x; the (a0, a1) region lies in the first quadrant, bounded above "
      "by the line a0 = a1 a2 / a3 and below by the a1 half-axis.";
  c.reading =
      "The region is {(a0, a1): a1 > 0, 0 < a0 < a1 a2 / a3} (a0 is the vertical axis of Fig. 2). Checked pointwise: "
      "P is stable exactly when the point satisfies these inequalities; and the D-curve is the printed one.";
  c.parameters = {{"a0", Q(-4), Q(16), true}, {"a1", Q(-4), Q(16), true}, positive("a2", 1, 16, 16), fixed("a3", Q(1))};
  c.parameters[0].special = {Q(0)};
  c.normalisation = "a3 = 1 (a(k) -> c lambda^k a(k) fixes one more, kept free to show the formula)";
  c.evaluate = [](const Point& p) {
    const Coefficients a{p[0], p[1], p[2], p[3]};
    Evaluation e;
    const bool inside = sgn(a[1]) > 0 && sgn(a[0]) > 0 && a[0] < a[1] * a[2] / a[3];
    const bool stable = is_stable(a);
    const auto dd = geom::decompose(geom::Section::coefficient_plane(a, 0, 1));
    // The curve (n1/d, n2/d) must be (a2 x, a3 x).
    const geom::Polynomial x({Q(0), Q(1)});
    const bool curve_ok = dd.has_curve() && dd.n1 == Q(a[2]) * x * dd.d && dd.n2 == Q(a[3]) * x * dd.d;
    e.formulas.push_back({"D-curve", "a1 = a3 x, a0 = a2 x",
                          "a0 = (" + geom::to_string(dd.n1, "x") + ") / (" + geom::to_string(dd.d, "x") + "), a1 = (" +
                              geom::to_string(dd.n2, "x") + ") / (" + geom::to_string(dd.d, "x") + ")",
                          curve_ok});
    e.conclusion = truth(inside == stable && curve_ok);
    e.detail = std::string("the point is ") + (stable ? "stable" : "not stable") + " and " +
               (inside ? "inside" : "outside") + " the printed region";
    e.witnesses.push_back(polynomial_witness("P at the point", a));
    plot_plane(e, a, 0, 1, true);
    return e;
  };
  c.proof =
      "Routh-Hurwitz for n = 3: a0, a1, a2, a3 > 0 and a1 a2 > a0 a3; with a2, a3 > 0 this is a1 > 0 and "
      "0 < a0 < a1 a2 / a3. The D-curve: P(j w) = a0 - a2 x + j w (a1 - a3 x) = 0 with x = w^2.";
  return c;
}

const bool registered = register_claim(make());

}  // namespace
}  // namespace stabgeom::proofs::builtin::nik22_n3_region
