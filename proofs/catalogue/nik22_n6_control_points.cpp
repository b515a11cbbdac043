// nik22.n6.control-points: the characteristic points A, A1, B, B1 of the (a2, a3) plane, n = 6.
#include "proofs/catalogue/common.hpp"

namespace stabgeom::proofs::builtin::nik22_n6_control_points {
namespace {

std::vector<Parameter> space() {
  return {positive("a4", 1, 16, 16), fixed("a5", Q(1)), fixed("a6", Q(1)), {"eps", fraction(1, 256), fraction(1, 8)}};
}

// Whether the (a0, a1) region of a0 + a1 s + a2 s^2 + a3 s^3 + a4 s^4 + a5 s^5 + a6 s^6 is non-empty.
bool nonempty(const Q& a2, const Q& a3, const Q& a4, const Q& a5, const Q& a6) {
  return !plane_region({Q(0), Q(0), a2, a3, a4, a5, a6}, 0, 1, false).topology.empty;
}

const std::string kSource = kSourceA + ", §5, Fig. 5-7";

Claim point(bool a1_point) {
  Claim c;
  c.id = a1_point ? "nik22.n6.control-points.A1" : "nik22.n6.control-points.A";
  c.source = kSource;
  c.statement =
      a1_point ? "n = 6, (a2, a3) plane: A1 (a3 = a4 a5 / (2 a6), a2 = a4^2 / (4 a6)) is a characteristic point of the "
                 "trace of the stability domain."
               : "n = 6, (a2, a3) plane: A (a3 = 2 a4 a5 / (3 a6), a2 = a4^2 / (3 a6)) is a characteristic point of the "
                 "trace of the stability domain (the set of (a2, a3) whose (a0, a1) region is non-empty).";
  c.reading =
      a1_point
          ? "'Characteristic' is read as: A1 is the vertex (largest a2) of the parabola mu2 + mu3 = 1, i.e. a2 = (a3 a4 / "
            "a5)(1 - a3 a6 / (a4 a5)), the self-intersection threshold of nik22.n6.lemma2. Checked: the vertex formula "
            "exactly; and how the trace behaves there, exactly, at a2 = a2(A1)(1 -+ eps)."
          : "'Characteristic' is read as: A is the vertex (largest a2) of the parabola bounding P̂'s stability in "
            "Example 3, a2 = (a3 / a5)(a4 - 3 a3 a6 / (4 a5)); so no point above A is in the trace (nik23.lemma3_2."
            "necessary). Checked exactly: the vertex formula; the region is empty at a2 = a2(A)(1 + eps) and non-empty "
            "at a2 = a2(A)(1 - eps), a3 = a3(A).";
  c.parameters = space();
  c.normalisation = "a5 = a6 = 1 (a(k) -> c lambda^k a(k)); eps in [1/256, 1/8] the offset around the point";
  // A1's claim is its formulas, which its form states (ids are lower case, so it is named).
  if (a1_point) c.forms = {{"nik22.n6.control-points.a1.fixed-degree"}};
  c.evaluate = [a1_point](const Point& p) {
    const Q &a4 = p[0], &a5 = p[1], &a6 = p[2], &eps = p[3];
    const Q a3 = a1_point ? Q(a4 * a5 / (2 * a6)) : Q(2 * a4 * a5 / (3 * a6));
    const Q a2 = a1_point ? Q(a4 * a4 / (4 * a6)) : Q(a4 * a4 / (3 * a6));
    // The parabola a2 = alpha a3 - beta a3^2 and its vertex a3 = alpha / (2 beta), a2 = alpha^2 / (4 beta).
    const Q alpha = a4 / a5, beta = a1_point ? Q(a6 / (a5 * a5)) : Q(3 * a6 / (4 * a5 * a5));
    Evaluation e;
    e.formulas.push_back({"a3 of the vertex", to_string(a3), to_string(Q(alpha / (2 * beta))), a3 == alpha / (2 * beta)});
    e.formulas.push_back({"a2 of the vertex", to_string(a2), to_string(Q(alpha * alpha / (4 * beta))),
                          a2 == alpha * alpha / (4 * beta)});
    const bool below = nonempty(Q(a2 * (1 - eps)), a3, a4, a5, a6), above = nonempty(Q(a2 * (1 + eps)), a3, a4, a5, a6);
    e.detail = std::string("the (a0, a1) region is ") + (below ? "non-empty" : "empty") + " at a2 = a2(point)(1 - eps) and " +
               (above ? "non-empty" : "empty") + " at a2(point)(1 + eps), a3 = a3(point)";
    const bool formulas_ok = e.formulas[0].equal && e.formulas[1].equal;
    // A: the trace ends at A (empty above, non-empty below). A1: the formula only (the
    // trace's behaviour there is reported, not claimed).
    e.conclusion = truth(formulas_ok && (a1_point || (below && !above)));
    Coefficients at{Q(0), Q(0), Q(a2 * (1 - eps)), a3, a4, a5, a6};
    e.witnesses.push_back({"the (a0, a1) plane just below the point", "", plane_command("region", at, 0, 1)});
    plot_plane(e, at, 0, 1, false);
    return e;
  };
  return c;
}

Claim b_points() {
  Claim c;
  c.id = "nik22.n6.control-points.B";
  c.source = kSource;
  c.statement = "n = 6: the points B (a3 = a4 a5 / a6) and B1 (a3 = 3 a4 a5 / (4 a6)) on the ray OB are characteristic "
                "points of the trace of the stability domain and of its projection.";
  c.reading = "Only the a3 coordinates of B and B1 are printed; the ray OB and the a2 coordinates are in the lost figure. "
              "No reading recovers a property to check, so the claim is reported inconclusive, not guessed.";
  c.parameters = {positive("a4", 1, 16, 16), fixed("a5", Q(1)), fixed("a6", Q(1))};
  c.normalisation = "a5 = a6 = 1";
  c.evaluate = [](const Point&) {
    Evaluation e;
    e.conclusion = Truth::unknown;
    e.detail = "the a2 coordinates of B, B1 and the ray OB are not in the text";
    return e;
  };
  return c;
}

Claim point_a1() {
  Claim c = point(true);
  c.proof = "The parabola a2 = (a4 / a5) a3 - (a6 / a5^2) a3^2 (mu2 + mu3 = 1 with mu2 = a2 a5 / (a3 a4), mu3 = "
            "a3 a6 / (a4 a5)) has its vertex at a3 = a4 a5 / (2 a6), a2 = a4^2 / (4 a6).";
  return c;
}

const bool registered = register_claim(point(false)) && register_claim(point_a1()) && register_claim(b_points());

}  // namespace
}  // namespace stabgeom::proofs::builtin::nik22_n6_control_points
