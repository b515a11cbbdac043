// nik22.n5.a2a1.frequencies and nik22.n5.a2a1.existence: the n = 5 region in the (a2, a1)
// plane with a0 fixed (Statements 2.1 and 2.2, which print the same condition).
#include "proofs/catalogue/common.hpp"

#include <cmath>

namespace stabgeom::proofs::builtin::nik22_n5_a2a1 {
namespace {

// a4 = a5 = 1 by the scaling; a0 = r a3^2 a4 / (4 a5^2), so r = 1 is the printed bound.
std::vector<Parameter> space() {
  std::vector<Parameter> ps{positive("a3", 1, 16, 16), positive("r", 1, 16, 4), fixed("a4", Q(1)), fixed("a5", Q(1))};
  ps[1].special = {Q(1)};
  return ps;
}

Coefficients coefficients(const Point& p) {
  const Q &a3 = p[0], &r = p[1], &a4 = p[2], &a5 = p[3];
  return {Q(r * a3 * a3 * a4 / (4 * a5 * a5)), Q(0), Q(0), a3, a4, a5};
}

const std::string kNormalisation = "a4 = a5 = 1 (a(k) -> c lambda^k a(k)); a0 = r a3^2 a4 / (4 a5^2), r in [1/16, 4]";

Claim frequencies() {
  Claim c;
  c.id = "nik22.n5.a2a1.frequencies";
  c.source = kSourceA + ", §4, eq. (6)-(8), (17)-(19)";
  c.statement = "n = 5, (a2, a1) plane with a0 fixed: the D-curve is a1 = a3 x - a5 x^2, a2 = (a0 + a4 x^2) / x; its "
                "self-intersection M3 has x1,2 = (a3 a4 -+ sqrt(a3^2 a4^2 - 4 a0 a4 a5^2)) / (2 a4 a5), x1 + x2 = a3 / a5.";
  c.reading = "x1, x2 of (8)/(19) are the roots of (17) a4 a5 x^2 - a3 a4 x + a0 a5 = 0: x1 + x2 = a3 / a5 and x1 x2 = "
              "a0 / a4. Checked exactly at every double point of the exact D-curve, and the curve against (6), (7).";
  c.parameters = space();
  c.normalisation = kNormalisation;
  c.evaluate = [](const Point& p) {
    const Coefficients a = coefficients(p);
    const auto dd = geom::decompose(geom::Section::coefficient_plane(a, 1, 2));
    Evaluation e;
    // (6), (7): a1 = n1 / d, a2 = n2 / d must be (a3 x - a5 x^2) and (a0 + a4 x^2) / x.
    const geom::Polynomial x({Q(0), Q(1)});
    const bool curve_ok = dd.has_curve() && dd.n1 * x == geom::Polynomial({Q(0), a[3], Q(-a[5])}) * dd.d * x &&
                          dd.n2 * x == geom::Polynomial({a[0], Q(0), a[4]}) * dd.d;
    e.formulas.push_back({"D-curve (6), (7)", "a1 = a3 x - a5 x^2, a2 = (a0 + a4 x^2) / x",
                          "a1 = (" + geom::to_string(dd.n1, "x") + ") / (" + geom::to_string(dd.d, "x") + "), a2 = (" +
                              geom::to_string(dd.n2, "x") + ") / (" + geom::to_string(dd.d, "x") + ")",
                          curve_ok});
    const auto si = geom::find_self_intersections(geom::as_parametric(dd));
    e.hypothesis = truth(!si.points.empty());
    bool all = curve_ok && !si.overlap;
    for (const auto& d : si.points) {
      e.formulas.push_back({"x1 + x2 (18)", "a3 / a5 = " + to_string(Q(a[3] / a[5])), std::to_string(d.sum.approx()),
                            equals(d.sum, a[3] / a[5])});
      e.formulas.push_back({"x1 x2 from (8)", "a0 / a4 = " + to_string(Q(a[0] / a[4])), std::to_string(d.product.approx()),
                            equals(d.product, a[0] / a[4])});
      all = all && e.formulas[e.formulas.size() - 1].equal && e.formulas[e.formulas.size() - 2].equal;
    }
    e.conclusion = truth(all);
    e.detail = std::to_string(si.points.size()) + " double point(s) of the (a2, a1) D-curve (exact), " + describe(a);
    e.witnesses.push_back({"the (a1, a2) D-curve", "", plane_command("curve", a, 1, 2)});
    plot_plane(e, a, 1, 2, false);
    return e;
  };
  c.proof =
      "a1(x1) = a1(x2) with x1 != x2 gives a3 = a5 (x1 + x2); a2(x1) = a2(x2) gives a0 (x2 - x1) / (x1 x2) = "
      "a4 (x2 - x1), so x1 x2 = a0 / a4. x1, x2 are the roots of x^2 - (a3 / a5) x + a0 / a4, which is (17) divided "
      "by a4 a5, and (8) is the quadratic formula for it.";
  return c;
}

struct Region {
  Coefficients a;
  Q bound;
  PlaneRegion region;
};

Region region_at(const Point& p) {
  Region r;
  r.a = coefficients(p);
  r.bound = r.a[3] * r.a[3] * r.a[4] / (4 * r.a[5] * r.a[5]);
  r.region = plane_region(r.a, 1, 2, false);
  return r;
}

Evaluation describe_region(const Region& r) {
  Evaluation e;
  e.detail = "a0 = " + to_string(r.a[0]) + ", bound a3^2 a4 / (4 a5^2) = " + to_string(r.bound) + ": the (a1, a2) region is " +
             (r.region.topology.empty ? "empty" : "non-empty") + " (exact)";
  e.witnesses.push_back(region_witness(r.region, r.a, 1, 2));
  plot_plane(e, r.a, 1, 2, false);
  return e;
}

Claim existence(bool necessary) {
  Claim c;
  c.id = std::string("nik22.n5.a2a1.existence.") + (necessary ? "necessary" : "sufficient");
  c.source = kSourceA + ", §4, Statements 2.1, 2.2, eq. (9)-(12), (20)-(21)";
  c.statement = necessary ? "n = 5: if the (a2, a1) region is non-empty, then a0 <= a3^2 a4 / (4 a5^2)."
                          : "n = 5: if a0 <= a3^2 a4 / (4 a5^2), the (a2, a1) region is non-empty; at equality it "
                            "contracts to the point a1 = a3^2 / (4 a5), a2 = a3 a4 / a5.";
  c.reading =
      "The region is the set of stable points, an open set. 'Contracts to a point' at equality is read as: the region is "
      "empty there and the D-curve's tangential double point x1 = x2 = a3 / (2 a5) sits at the printed point (compared "
      "exactly). The boundary case r = 1 is drawn on purpose.";
  c.parameters = space();
  c.normalisation = kNormalisation;
  c.evaluate = [necessary](const Point& p) {
    const Region r = region_at(p);
    Evaluation e = describe_region(r);
    const bool nonempty = !r.region.topology.empty;
    const bool within = r.a[0] <= r.bound;
    e.hypothesis = truth(necessary ? nonempty : within);
    e.conclusion = truth(necessary ? within : nonempty);
    if (!necessary && r.a[0] == r.bound) {
      // The printed point of contraction against the curve at x = a3 / (2 a5).
      const Q x = r.a[3] / (2 * r.a[5]);
      const auto pt = r.region.dd.curve_point(x);
      const Q a1 = r.a[3] * r.a[3] / (4 * r.a[5]), a2 = r.a[3] * r.a[4] / r.a[5];
      e.formulas.push_back({"point of contraction (11), (12)", "(" + to_string(a1) + ", " + to_string(a2) + ")",
                            pt ? "(" + to_string(pt->first) + ", " + to_string(pt->second) + ")" : "none",
                            pt && pt->first == a1 && pt->second == a2});
    }
    return e;
  };
  if (!necessary) {
    c.corrected_by = "nik22.n5.a2a1.existence.corrected";
    c.fails_where = "only on the boundary case a0 = a3^2 a4 / (4 a5^2), where the region has contracted to a point "
                    "that is not stable; for a0 below the bound it holds";
    // The boundary case: the closer r = a0 / bound is to 1, the closer to the violation.
    c.margin = [](const std::vector<double>& v) { return -std::fabs(v[1] - 1); };
  }
  return c;
}

Claim existence_corrected() {
  Claim c;
  c.id = "nik22.n5.a2a1.existence.corrected";
  c.source = kSourceA + ", §4, Statements 2.1, 2.2 (corrected)";
  c.statement = "n = 5: the (a2, a1) region is non-empty iff a0 < a3^2 a4 / (4 a5^2) (strictly).";
  c.reading = "The printed condition with '<' for '<=': at equality the region has shrunk to a point, which is not stable.";
  c.parameters = space();
  c.normalisation = kNormalisation;
  c.evaluate = [](const Point& p) {
    const Region r = region_at(p);
    Evaluation e = describe_region(r);
    e.conclusion = truth(r.region.topology.empty == (r.a[0] >= r.bound));
    return e;
  };
  return c;
}

const bool registered = register_claim(frequencies()) && register_claim(existence(true)) &&
                        register_claim(existence(false)) && register_claim(existence_corrected());

}  // namespace
}  // namespace stabgeom::proofs::builtin::nik22_n5_a2a1
