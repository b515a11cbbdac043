// nik22.n5.lemma2: the n = 5 (a0, a1) D-curve a1 = a3 x - a5 x^2, a0 = a2 x - a4 x^2 has
// no self-intersection iff mu2 < 1. Split into its two directions, and corrected.
#include "proofs/catalogue/common.hpp"

namespace stabgeom::proofs::builtin::nik22_n5_lemma2 {
namespace {

// The curve depends on a2..a5 only; a4 = a5 = 1 by the scaling, so mu2 = a2 / a3.
std::vector<Parameter> space() {
  return {positive("a2", 1, 16, 16), positive("a3", 1, 16, 16), fixed("a4", Q(1)), fixed("a5", Q(1))};
}

struct Facts {
  Coefficients a;
  Q mu2;
  geom::SelfIntersections si;
  bool self_intersects() const { return si.overlap || !si.points.empty(); }
  std::string detail() const {
    return "mu2 = " + to_string(mu2) + "; the D-curve (x > 0) has " +
           (si.overlap ? std::string("infinitely many double points (it retraces itself)")
                       : std::to_string(si.points.size()) + " double point(s)") +
           " (exact, CGAL's algebraic kernel)";
  }
};

Facts facts(const Point& p) {
  Facts f;
  f.a = {Q(0), Q(0), p[0], p[1], p[2], p[3]};
  f.mu2 = f.a[2] * f.a[5] / (f.a[3] * f.a[4]);
  f.si = plane_self_intersections(f.a, 0, 1);
  return f;
}

// mu2 = 1: a2 = a3 a4 / a5, the threshold of the "iff".
std::vector<Boundary> threshold() {
  return {{"mu2 = 1", [ps = space()](const Point& p) { return with_parameter(ps, p, 0, Q(p[1] * p[2] / p[3])); }}};
}

Witness curve_witness(const Facts& f) {
  return {"the (a0, a1) D-curve", f.si.overlap ? "retraces itself" : std::to_string(f.si.points.size()) + " double points",
          plane_command("curve", f.a, 0, 1)};
}

const std::string kProof =
    "Both coordinates are quadratic in x: a0(x1) - a0(x2) = (x1 - x2)(a2 - a4 (x1 + x2)) and a1(x1) - a1(x2) = "
    "(x1 - x2)(a3 - a5 (x1 + x2)). A double point x1 != x2 needs x1 + x2 = a2 / a4 = a3 / a5, that is mu2 = 1; "
    "and at mu2 = 1 every pair of positive x1 != x2 with x1 + x2 = a3 / a5 is one (the curve runs out and back "
    "along the same arc).";

Claim sufficient() {
  Claim c;
  c.id = "nik22.n5.lemma2.sufficient";
  c.boundaries = threshold();
  c.source = kSourceA + ", §3, Lemma 2, eq. (2)-(5)";
  c.statement = "n = 5: if mu2 < 1, the (a0, a1) D-curve a1 = a3 x - a5 x^2, a0 = a2 x - a4 x^2 does not self-intersect.";
  c.reading = "x ranges over [0, inf) as in (4); x = 0 is a single point, so the open range (0, inf) is checked.";
  c.parameters = space();
  c.normalisation = "a4 = a5 = 1 (a(k) -> c lambda^k a(k)); mu2 = a2 / a3";
  c.evaluate = [](const Point& p) {
    const Facts f = facts(p);
    Evaluation e;
    e.hypothesis = truth(f.mu2 < 1);
    e.conclusion = truth(!f.self_intersects());
    e.detail = f.detail();
    e.witnesses.push_back(curve_witness(f));
    plot_plane(e, f.a, 0, 1, false);
    return e;
  };
  c.proof = kProof;
  return c;
}

Claim necessary() {
  Claim c;
  c.id = "nik22.n5.lemma2.necessary";
  c.boundaries = threshold();
  c.source = kSourceA + ", §3, Lemma 2, eq. (2)-(5)";
  c.statement = "n = 5: if the (a0, a1) D-curve (2) does not self-intersect, then mu2 < 1.";
  c.reading = "The \"only if\" half of \"necessary and sufficient\".";
  c.parameters = space();
  c.parameters[0].special = {Q(1)};  // mu2 = 1 with a3 = 1
  c.normalisation = "a4 = a5 = 1; mu2 = a2 / a3";
  c.evaluate = [](const Point& p) {
    const Facts f = facts(p);
    Evaluation e;
    e.hypothesis = truth(!f.self_intersects());
    e.conclusion = truth(f.mu2 < 1);
    e.detail = f.detail();
    e.witnesses.push_back(curve_witness(f));
    plot_plane(e, f.a, 0, 1, false);
    return e;
  };
  c.corrected_by = "nik22.n5.lemma2.corrected";
  // mu2 - 1: the hypothesis fails only at mu2 = 1, the conclusion wherever mu2 >= 1.
  c.margin = [](const std::vector<double>& v) { return v[0] * v[3] / (v[1] * v[2]) - 1; };
  c.fails_where = "for every mu2 > 1: the curve has no double point there either (a double point needs mu2 = 1)";
  return c;
}

Claim corrected() {
  Claim c;
  c.id = "nik22.n5.lemma2.corrected";
  c.source = kSourceA + ", §3, Lemma 2 (corrected)";
  c.statement = "n = 5: the (a0, a1) D-curve (2) self-intersects if and only if mu2 = 1, and then it retraces itself.";
  c.reading = "What the proof of Lemma 2 shows: a double point forces x1 + x2 = a2 / a4 = a3 / a5.";
  c.parameters = {positive("a3", 1, 16, 16), positive("mu2", 1, 4, 4), fixed("a4", Q(1)), fixed("a5", Q(1))};
  c.parameters[1].special = {Q(1)};
  c.normalisation = "a4 = a5 = 1; a2 = mu2 a3";
  c.evaluate = [](const Point& p) {
    const Facts f = facts(Point{{Q(p[1] * p[0]), p[0], p[2], p[3]}});
    Evaluation e;
    e.conclusion = truth(f.self_intersects() == (f.mu2 == 1) && (f.mu2 != 1 || f.si.overlap));
    e.detail = f.detail();
    e.witnesses.push_back(curve_witness(f));
    plot_plane(e, f.a, 0, 1, false);
    return e;
  };
  c.proof = kProof;
  return c;
}

const bool registered = register_claim(sufficient()) && register_claim(necessary()) && register_claim(corrected());

}  // namespace
}  // namespace stabgeom::proofs::builtin::nik22_n5_lemma2
