// nik22.n6.lemma2: the n = 6 (a0, a1) D-curve a1 = a3 x - a5 x^2, a0 = a2 x - a4 x^2 + a6 x^3
// has no self-intersection iff mu2 + mu3 < 1; its double points satisfy (30)-(32).
#include "proofs/catalogue/common.hpp"

namespace stabgeom::proofs::builtin::nik22_n6_lemma2 {
namespace {

// a5 = a6 = 1 by the scaling; mu2 = a2 / (a3 a4), mu3 = a3 / a4.
std::vector<Parameter> space() {
  return {positive("a2", 1, 16, 16), positive("a3", 1, 16, 16), positive("a4", 1, 16, 16), fixed("a5", Q(1)),
          fixed("a6", Q(1))};
}

struct Facts {
  Coefficients a;
  Q mu2, mu3;
  geom::SelfIntersections si;
  bool self_intersects() const { return si.overlap || !si.points.empty(); }
  std::string detail() const {
    return "mu2 = " + to_string(mu2) + ", mu3 = " + to_string(mu3) + ", mu2 + mu3 = " + to_string(Q(mu2 + mu3)) +
           "; the D-curve (x > 0) has " +
           (si.overlap ? std::string("infinitely many double points") : std::to_string(si.points.size()) + " double point(s)") +
           " (exact)";
  }
};

Facts facts(const Coefficients& a) {
  Facts f;
  f.a = a;
  f.mu2 = a[2] * a[5] / (a[3] * a[4]);
  f.mu3 = a[3] * a[6] / (a[4] * a[5]);
  f.si = plane_self_intersections(a, 0, 1);
  return f;
}

Coefficients coefficients(const Point& p) { return {Q(0), Q(0), p[0], p[1], p[2], p[3], p[4]}; }

// The thresholds mu2 + mu3 = 1 and 4 mu2 + 3 mu3 = 4, solved for a2:
// a2 = (a3 a4 / a5)(1 - c a3 a6 / (a4 a5)) with c = 1 and c = 3/4.
std::vector<Boundary> thresholds() {
  auto on = [](Q c) {
    return [c, ps = space()](const Point& p) {
      const Q &a3 = p[1], &a4 = p[2], &a5 = p[3], &a6 = p[4];
      return with_parameter(ps, p, 0, Q(a3 * a4 / a5 * (1 - c * a3 * a6 / (a4 * a5))));
    };
  };
  return {{"mu2 + mu3 = 1", on(Q(1))}, {"4 mu2 + 3 mu3 = 4", on(fraction(3, 4))}};
}

Witness curve_witness(const Facts& f) {
  return {"the (a0, a1) D-curve", std::to_string(f.si.points.size()) + " double point(s)", plane_command("curve", f.a, 0, 1)};
}

const std::string kDerivation =
    "(28) / (x2 - x1) gives x1 + x2 = s = a3 / a5; (29) / (x2 - x1) gives a2 - a4 s + a6 (s^2 - x1 x2) = 0, so "
    "x1 x2 = p = (a2 - a4 s + a6 s^2) / a6, and x1, x2 are the two roots of x^2 - s x + p, which is (31) divided "
    "by a6. They are real, distinct and positive iff p > 0, i.e. mu2 + mu3 > 1, and s^2 > 4 p, i.e. "
    "4 mu2 + 3 mu3 < 4. So there is at most one double point, and there is one iff 1 < mu2 + mu3 and "
    "4 mu2 + 3 mu3 < 4.";

Claim direction(bool necessary) {
  Claim c;
  c.id = necessary ? "nik22.n6.lemma2.necessary" : "nik22.n6.lemma2.sufficient";
  c.source = kSourceA + ", §5, Lemma 2, eq. (22)-(32)";
  c.statement = necessary ? "n = 6: if the (a0, a1) D-curve (22), (23) does not self-intersect, then mu2 + mu3 < 1."
                          : "n = 6: if mu2 + mu3 < 1, the (a0, a1) D-curve (22), (23) does not self-intersect.";
  c.reading = "Double points with 0 < x1 < x2 < inf as in (27); decided exactly (CGAL's algebraic kernel).";
  c.parameters = space();
  c.boundaries = thresholds();
  c.normalisation = "a5 = a6 = 1 (a(k) -> c lambda^k a(k)); mu2 = a2 / (a3 a4), mu3 = a3 / a4";
  c.evaluate = [necessary](const Point& p) {
    const Facts f = facts(coefficients(p));
    Evaluation e;
    const bool small = f.mu2 + f.mu3 < 1;
    e.hypothesis = truth(necessary ? !f.self_intersects() : small);
    e.conclusion = truth(necessary ? small : !f.self_intersects());
    e.detail = f.detail();
    e.witnesses.push_back(curve_witness(f));
    plot_plane(e, f.a, 0, 1, false);
    return e;
  };
  if (!necessary) c.proof = kDerivation;
  if (necessary) {
    c.corrected_by = "nik22.n6.lemma2.corrected";
    // Violated where mu2 + mu3 >= 1 although (31) has no pair of positive roots, i.e.
    // 4 mu2 + 3 mu3 >= 4: the smaller of the two distances.
    c.margin = [](const std::vector<double>& v) {
      const double mu2 = v[0] * v[3] / (v[1] * v[2]), mu3 = v[1] * v[4] / (v[2] * v[3]);
      return std::min(mu2 + mu3 - 1, 4 * mu2 + 3 * mu3 - 4);
    };
    c.fails_where = "wherever mu2 + mu3 >= 1 and 4 mu2 + 3 mu3 >= 4: (31) then has no pair of real positive roots";
  }
  return c;
}

Claim corrected() {
  Claim c;
  c.id = "nik22.n6.lemma2.corrected";
  c.source = kSourceA + ", §5, Lemma 2 (corrected)";
  c.statement = "n = 6: the (a0, a1) D-curve (22), (23) self-intersects iff mu2 + mu3 > 1 and 4 mu2 + 3 mu3 < 4, "
                "and then in exactly one point.";
  c.reading = "The discriminant of (31), which the printed proof leaves out, adds the second condition.";
  c.parameters = space();
  c.boundaries = thresholds();
  c.normalisation = "a5 = a6 = 1";
  c.evaluate = [](const Point& p) {
    const Facts f = facts(coefficients(p));
    Evaluation e;
    const bool predicted = f.mu2 + f.mu3 > 1 && 4 * f.mu2 + 3 * f.mu3 < 4;
    e.conclusion = truth(!f.si.overlap && f.si.points.size() == (predicted ? 1u : 0u));
    e.detail = f.detail() + "; predicted " + (predicted ? "one" : "none");
    e.witnesses.push_back(curve_witness(f));
    plot_plane(e, f.a, 0, 1, false);
    return e;
  };
  c.proof = kDerivation;
  return c;
}

Claim frequencies() {
  Claim c;
  c.id = "nik22.n6.lemma2.frequencies";
  c.source = kSourceA + ", §5, eq. (30)-(32)";
  c.statement = "n = 6: a double point of the (a0, a1) D-curve has x1 + x2 = a3 / a5 (30), and x1 solves the "
                "quadratic (31) mu3 (a4^2 / a6)(mu2 + mu3 - 1) - mu3 a4 x + a6 x^2 = 0, with roots (32).";
  c.reading = "Checked at every exact double point: x1 + x2 equals a3 / a5 exactly, and x1 x2 equals the product of "
              "the roots of (31) exactly (so x1 and x2 are its two roots (32)).";
  c.parameters = space();
  c.normalisation = "a5 = a6 = 1";
  c.evaluate = [](const Point& p) {
    const Coefficients a = coefficients(p);
    const Facts f = facts(a);
    Evaluation e;
    e.hypothesis = truth(!f.si.points.empty());
    bool all = !f.si.overlap;
    const Q s = a[3] / a[5];
    // (31) divided by a6: x^2 - (mu3 a4 / a6) x + mu3 (a4^2 / a6^2)(mu2 + mu3 - 1).
    const Q sum31 = f.mu3 * a[4] / a[6], prod31 = f.mu3 * a[4] * a[4] / (a[6] * a[6]) * (f.mu2 + f.mu3 - 1);
    for (const auto& d : f.si.points) {
      e.formulas.push_back({"x1 + x2 (30)", "a3 / a5 = " + to_string(s), std::to_string(d.sum.approx()), equals(d.sum, s)});
      e.formulas.push_back({"x1 + x2 from (31)", "mu3 a4 / a6 = " + to_string(sum31), std::to_string(d.sum.approx()),
                            equals(d.sum, sum31)});
      e.formulas.push_back({"x1 x2 from (31)", to_string(prod31), std::to_string(d.product.approx()),
                            equals(d.product, prod31)});
      for (std::size_t k = e.formulas.size() - 3; k < e.formulas.size(); ++k) all = all && e.formulas[k].equal;
    }
    e.conclusion = truth(all);
    e.detail = f.detail();
    e.witnesses.push_back(curve_witness(f));
    plot_plane(e, f.a, 0, 1, false);
    return e;
  };
  c.proof = kDerivation;
  return c;
}

const bool registered = register_claim(direction(true)) && register_claim(direction(false)) &&
                        register_claim(corrected()) && register_claim(frequencies());

}  // namespace
}  // namespace stabgeom::proofs::builtin::nik22_n6_lemma2
