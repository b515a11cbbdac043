// nik22.n5.a2a1.curvature: the printed curvature K = -+ 2 B1 x / B2 of §4, eq. (13)-(16).
#include "proofs/recheck.hpp"
#include "proofs/catalogue/common.hpp"

namespace stabgeom::proofs::builtin::nik22_n5_curvature {
namespace {

std::vector<Parameter> space() {
  return {positive("a2", 1, 16, 16), positive("a3", 1, 16, 16), positive("x", 1, 64, 16), fixed("a4", Q(1)),
          fixed("a5", Q(1))};
}

struct Facts {
  Q b1_printed, b2_printed, b1, b2, k2_exact;
  bool regular = false;
};

// The curve (2) of §3: a0 = a2 x - a4 x^2, a1 = a3 x - a5 x^2. B1 = a0'' a1' - a1'' a0' and
// B2 = a0'^2 + a1'^2 are computed from it, K^2 by geom::curvature_at.
Facts facts(const Point& p) {
  const Q &a2 = p[0], &a3 = p[1], &x = p[2], &a4 = p[3], &a5 = p[4];
  Facts f;
  f.b1_printed = -2 * (-a2 * a5 + a3 * a4);
  f.b2_printed = (a2 * a2 + a3 * a3) - 4 * x * (a2 * a4 + a3 * a5) + 4 * x * x * (a4 * a4 + a5 * a5);
  const Q d0 = a2 - 2 * a4 * x, d1 = a3 - 2 * a5 * x, dd0 = -2 * a4, dd1 = -2 * a5;
  f.b1 = dd0 * d1 - dd1 * d0;
  f.b2 = d0 * d0 + d1 * d1;
  const geom::ParametricCurve c{geom::Polynomial({Q(0), a2, Q(-a4)}), geom::Polynomial({Q(0), a3, Q(-a5)}),
                                geom::Polynomial({Q(1)}), Q(0), std::nullopt};
  if (const auto k = geom::curvature_at(c, x)) {
    f.regular = true;
    f.k2_exact = k->squared;
  }
  return f;
}

const std::string kReading =
    "The formulas (15), (16) are those of the (a0, a1) curve (2) of §3: a0' = a2 - 2 a4 x, a1' = a3 - 2 a5 x, so "
    "B1 = a0'' a1' - a1'' a0' and B2 = a0'^2 + a1'^2 there (the text places them in §4, on the (a2, a1) plane, where "
    "they do not fit). The sign of K depends on the orientation, so K^2 is compared: printed (2 B1 x / B2)^2 against "
    "the exact curvature (x'y'' - y'x'')^2 / (x'^2 + y'^2)^3 at the same x.";

Evaluation evaluate(const Point& p, bool printed) {
  const Facts f = facts(p);
  Evaluation e;
  e.hypothesis = truth(f.regular);
  e.formulas.push_back({"B1 (15)", to_string(f.b1_printed), to_string(f.b1), f.b1_printed == f.b1});
  e.formulas.push_back({"B2 (16)", to_string(f.b2_printed), to_string(f.b2), f.b2_printed == f.b2});
  const Q k2 = printed ? Q(4 * f.b1_printed * f.b1_printed * p[2] * p[2] / (f.b2_printed * f.b2_printed))
                       : Q(f.b1_printed * f.b1_printed / (f.b2_printed * f.b2_printed * f.b2_printed));
  e.formulas.push_back({printed ? "K^2 from (14)" : "K^2 = B1^2 / B2^3", to_string(k2), to_string(f.k2_exact),
                        k2 == f.k2_exact});
  bool all = true;
  for (const auto& g : e.formulas) all = all && g.equal;
  e.conclusion = truth(all);
  e.detail = all ? "the printed formulas equal the exact values" : "a printed formula differs from the exact value";
  // The curve itself, for an independent look at its shape (curvature signs, inflections).
  const Q &a2 = p[0], &a3 = p[1], &a4 = p[3], &a5 = p[4];
  e.witnesses.push_back({"the exact K^2 at x = " + to_string(p[2]), to_string(f.k2_exact),
                         recheck::parametric_curve(std::vector<Q>{Q(0), a2, Q(-a4)},
                                                              std::vector<Q>{Q(0), a3, Q(-a5)}, "0,inf")});
  return e;
}

Claim printed() {
  Claim c;
  c.id = "nik22.n5.a2a1.curvature";
  c.source = kSourceA + ", §4, eq. (13)-(16)";
  c.statement = "The curvature of the boundary curve is K = -+ 2 B1 x / B2 with B1 = -2(-a2 a5 + a3 a4) and B2 = "
                "(a2^2 + a3^2) - 4x(a2 a4 + a3 a5) + 4x^2(a4^2 + a5^2).";
  c.reading = kReading;
  c.parameters = space();
  c.normalisation = "a4 = a5 = 1; x the curve parameter in [1/64, 16]";
  c.evaluate = [](const Point& p) { return evaluate(p, true); };
  c.corrected_by = "nik22.n5.a2a1.curvature.corrected";
  c.fails_where = "(15) and (16) are right; (14) is not the curvature except at isolated x: K^2 = B1^2 / B2^3, "
                  "not 4 B1^2 x^2 / B2^2";
  return c;
}

Claim corrected() {
  Claim c;
  c.id = "nik22.n5.a2a1.curvature.corrected";
  c.source = kSourceA + ", §4, eq. (13)-(16) (corrected)";
  c.statement = "The curvature of the n = 5 (a0, a1) curve (2) is K = +- B1 / B2^(3/2), with B1 and B2 as printed.";
  c.reading = kReading + " Corrected: the 3/2 power of (13) kept, and no factor 2 x.";
  c.parameters = space();
  c.normalisation = "a4 = a5 = 1; x the curve parameter in [1/64, 16]";
  c.evaluate = [](const Point& p) { return evaluate(p, false); };
  c.proof = "K = (x'y'' - y'x'') / (x'^2 + y'^2)^(3/2) for any regular parametric curve, and (15), (16) are exactly "
            "the numerator and the base of the denominator for the curve (2).";
  return c;
}

const bool registered = register_claim(printed()) && register_claim(corrected());

}  // namespace
}  // namespace stabgeom::proofs::builtin::nik22_n5_curvature
