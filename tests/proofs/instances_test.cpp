// Every catalogue claim at hand-picked instances whose answers are derived here, by hand,
// independently of the claim's code (the derivation is the comment above each check).
#include <catch2/catch.hpp>

#include <cmath>
#include <map>
#include <set>

#include "geom/companion.hpp"
#include "proofs/claim.hpp"
#include "proofs/claim_file.hpp"
#include "proofs/predicates.hpp"

namespace proofs = stabgeom::proofs;
using proofs::Truth;
using stabgeom::Q;

namespace {

std::set<std::string> g_checked;  // the claims this file checks, for the coverage test

// The claim's evaluation at the given values; every other free parameter is 1 (or its
// lower end when 1 is outside its range): the claims ignore the factor parameters above
// the degree n.
proofs::Evaluation at(const std::string& id, const std::map<std::string, std::string>& given) {
  const proofs::Claim* c = proofs::find_claim(id);
  REQUIRE(c);
  g_checked.insert(id);
  std::string text;
  std::set<std::string> names;
  for (const auto& p : c->parameters) {
    names.insert(p.name);
    const auto it = given.find(p.name);
    if (p.lo == p.hi) {  // a fixed parameter may be given, at its value
      if (it != given.end()) CHECK(Q(it->second) == p.lo);
      continue;
    }
    std::string v = it != given.end() ? it->second : (p.lo <= 1 && 1 <= p.hi ? "1" : stabgeom::to_string(p.lo));
    text += (text.empty() ? "" : ",") + p.name + "=" + v;
  }
  for (const auto& [name, value] : given) {
    INFO(name);
    CHECK(names.count(name) == 1);
  }
  return c->evaluate(proofs::parse_point(*c, text, "instance"));
}

void expect(const proofs::Evaluation& e, Truth hypothesis, Truth conclusion) {
  INFO(e.detail);
  CHECK(e.hypothesis == hypothesis);
  CHECK(e.conclusion == conclusion);
}

const Truth yes = Truth::yes, no = Truth::no;

}  // namespace

namespace {

void coefficient_plane_claims_at_hand_derived_instances() {
  // (s + 1)(s^2 + s + 1) = s^3 + 2 s^2 + 2 s + 1: a0 ranges over (0, a1 a2 / a3) = (0, 4).
  expect(at("nik22.bounded", {{"n", "3"}}), yes, yes);
  // n = 3: the region {a1 > 0, 0 < a0 < a1 a2 / a3} is a wedge, convex.
  expect(at("nik23.thm3_1", {{"n", "3"}}), yes, yes);
  // n = 4: the region 0 < a0 < a1 (a2 a3 - a1 a4) / a3^2 lies under a concave function of a1.
  expect(at("nik22.lemma3", {{"n", "4"}, {"c2", "2"}}), yes, yes);
  // s^3 + s^2 + 2 s + 1 is stable (a1 a2 = 2 > a0 a3 = 1) and 0 < 1 < a1 a2 / a3; a0 = 3
  // gives a1 a2 < a0 a3, unstable, and 3 > 2: outside. Both agree with the printed region.
  expect(at("nik22.n3.region", {{"a0", "1"}, {"a1", "2"}}), yes, yes);
  expect(at("nik22.n3.region", {{"a0", "3"}, {"a1", "2"}}), yes, yes);
  // n = 4: a1 = a3 x is one-to-one in x, no double point; the parabola's printed points are
  // the roots and vertex of a0 = a2 x - x^2.
  expect(at("nik22.n4.lemma1", {{"a2", "1"}, {"a3", "1"}}), yes, yes);
  expect(at("nik22.n4.parabola", {{"a2", "2"}, {"a3", "3"}}), yes, yes);
  // The same quintic, a3 = 5, a4 = 3: sup a0 = 25 * 3 / 4, sup a1 = 25 / 4, sup a2 = 15, above 1, 3, 5.
  expect(at("nik22.sup-point", {{"n", "5"}}), yes, yes);
}

void n_5_d_curve_claims_at_hand_derived_instances() {
  // a2 = 2, a3 = 1, x = 1: a0' = a2 - 2x = 0, a1' = a3 - 2x = -1, a0'' = a1'' = -2, so
  // K^2 = (a0' a1'' - a1' a0'')^2 / (a0'^2 + a1'^2)^3 = 4. B1 = -2(-2 + 1) = 2, B2 = 5 - 12 + 8 = 1:
  // the printed (2 B1 x / B2)^2 = 16 differs, the corrected (B1 / B2^(3/2))^2 = 4 agrees.
  expect(at("nik22.n5.a2a1.curvature", {{"a2", "2"}, {"a3", "1"}, {"x", "1"}}), yes, no);
  expect(at("nik22.n5.a2a1.curvature.corrected", {{"a2", "2"}, {"a3", "1"}, {"x", "1"}}), yes, yes);
  // (s + 1/2)(s^2 + s/4 + 1)^2 has a5 = a4 = 1, a3 = 37/16, a0 = 1/2: a stable point of the
  // (a2, a1) plane at a0 = r a3^2 / 4 with r = 512 / 1369 < 1, so the region is not empty.
  expect(at("nik22.n5.a2a1.existence.sufficient", {{"a3", "37/16"}, {"r", "512/1369"}}), yes, yes);
  expect(at("nik22.n5.a2a1.existence.corrected", {{"a3", "37/16"}, {"r", "512/1369"}}), yes, yes);
  expect(at("nik22.n5.a2a1.existence.necessary", {{"a3", "37/16"}, {"r", "512/1369"}}), yes, yes);
  // A double point of a1 = a3 x - x^2, a2 = (a0 + x^2) / x has x1 + x2 = a3 and x1 x2 = a0:
  // the printed x1,2 are the roots of x^2 - a3 x + a0.
  expect(at("nik22.n5.a2a1.frequencies", {{"a3", "2"}, {"r", "1/2"}}), yes, yes);
  // mu2 = 1/2: a double point needs x1 + x2 = a3 = 1 (from a1) and x1 + x2 = a2 = 1/2 (from a0).
  expect(at("nik22.n5.lemma2.sufficient", {{"a2", "1/2"}, {"a3", "1"}}), yes, yes);
  // mu2 = 2 (a2 = 2, a3 = 1): x1 + x2 = 1 and = 2 at once, no double point, yet mu2 >= 1. The
  // corrected form (a double point iff mu2 = 1) holds there.
  expect(at("nik22.n5.lemma2.necessary", {{"a2", "2"}, {"a3", "1"}}), yes, no);
  expect(at("nik22.n5.lemma2.corrected", {{"a3", "1"}, {"mu2", "2"}}), yes, yes);
  // mu2 = 1: a0 = a1 = a3 x - x^2, which runs back over itself past x = a3 / 2.
  expect(at("nik22.n5.lemma2.corrected", {{"a3", "1"}, {"mu2", "1"}}), yes, yes);
  // Section a1 = a2 a3 / 4, a2 = 4 a1 / a3: a1 = a3 x - x^2, a0 = 4 (a3 x - x^2) x / a3 - x^2. At
  // x = a3 / 2 both derivatives vanish at (a0, a1) = (a3^2 / 4, a3^2 / 4): the printed cusp.
  expect(at("nik23.sec2b.nonconvex.cusp", {{"a3", "2"}}), yes, yes);
  // a0 = 0 at x = 3 a3 / 4, where a1 = 3 a3^2 / 16: at a3 = 2 that is 3/4, not the printed
  // (a3 - a4) a4 / a5 = 1; at a3 = 4 (a root of 3 a3^2 - 16 a3 + 16) both give 3.
  expect(at("nik23.sec2b.nonconvex.p2", {{"a3", "2"}}), yes, no);
  expect(at("nik23.sec2b.nonconvex.p2", {{"a3", "4"}}), yes, yes);
  expect(at("nik23.sec2b.nonconvex.p2.corrected", {{"a3", "2"}}), yes, yes);
}

void n_6_claims_at_hand_derived_instances() {
  // a5 = a6 = 1. A double point of a1 = a3 x - x^2, a0 = a2 x - a4 x^2 + x^3 has s = x1 + x2 = a3
  // and p = x1 x2 = a3^2 - a4 a3 + a2; it exists iff p > 0 and s^2 > 4 p.
  // a2 = 1/16, a3 = 1, a4 = 4: p < 0, none; mu2 + mu3 = 1/64 + 1/4 < 1.
  expect(at("nik22.n6.lemma2.sufficient", {{"a2", "1/16"}, {"a3", "1"}, {"a4", "4"}}), yes, yes);
  // a2 = 2, a3 = 1, a4 = 2: p = 1, s^2 < 4p, none; yet mu2 + mu3 = 1 + 1/2 >= 1.
  expect(at("nik22.n6.lemma2.necessary", {{"a2", "2"}, {"a3", "1"}, {"a4", "2"}}), yes, no);
  expect(at("nik22.n6.lemma2.corrected", {{"a2", "2"}, {"a3", "1"}, {"a4", "2"}}), yes, yes);
  // a2 = 9/8, a3 = 1, a4 = 2: p = 1/8, s^2 - 4p = 1/2, one double point; mu2 = 9/16, mu3 = 1/2:
  // mu2 + mu3 > 1 and 4 mu2 + 3 mu3 = 15/4 < 4. (31): mu3 a4^2 (mu2 + mu3 - 1) = 1/8 = p and
  // mu3 a4 = 1 = s.
  expect(at("nik22.n6.lemma2.corrected", {{"a2", "9/8"}, {"a3", "1"}, {"a4", "2"}}), yes, yes);
  expect(at("nik22.n6.lemma2.frequencies", {{"a2", "9/8"}, {"a3", "1"}, {"a4", "2"}}), yes, yes);
  // B has no printed property to check.
  CHECK(at("nik22.n6.control-points.B", {{"a4", "2"}}).conclusion == Truth::unknown);
}

void auxiliary_polynomial_claims_at_hand_derived_instances() {
  // d_k = 1: a2..a5 of the stable quintic 3 s^4 + 5 s^3 + 5 s^2 (+ 3 s + 1), whose own (a0, a1)
  // point is stable, so the region is not empty. P̂ = 5 + 5 s + 6 s^2 + 2 s^3: 5 * 6 > 5 * 2, stable;
  // a2 = 5 < a3 a4 / a5 = 15. Û = 5 - 6x, V̂ = 5 - 2x: V̂'Û - V̂Û' = 20 > 0, so
  // N = V̂Û' - ÛV̂' = -20 keeps the sign -1.
  for (const std::string id : {"nik23.lemma3_2.necessary", "nik23.lemma3_2.sufficient", "nik23.example2.necessary",
                               "nik23.example2.sufficient", "nik23.ineq3_8.necessary", "nik23.ineq3_8.sufficient",
                               "nik23.lemma3_11"}) {
    INFO(id);
    expect(at(id, {{"n", "5"}}), yes, yes);
  }
  // (s^2 + s + 1)^3: a2 = 6, a3 = 7, a4 = 6, a5 = 3: (7/3)(6 - 21/12) = 119/12 > 6.
  expect(at("nik23.example3.necessary", {{"n", "6"}}), yes, yes);
  expect(at("nik23.example3.sufficient", {{"n", "6"}}), yes, yes);
  // Û = 5 - 6x (root 5/6), V̂ = 5 - 2x (root 5/2): positive, simple, interlacing, Û(0) > 0;
  // da0/dx = Û and da1/dx = V̂ on the D-curve.
  expect(at("nik23.stmt3_6", {{"n", "5"}}), yes, yes);
  expect(at("nik23.stmt3_7", {{"n", "5"}}), yes, yes);
  // n = 6 with a2 = a3(A) a4 - 3 a3(A)^2 / 4 pushed past the vertex A = (a3, a2) = (2, 3) at
  // a4 = 3: P̂ = a2 + 2 s + 6 s^2 + 2 s^3 + 3 s^4 is stable iff 2 * 6 * 2 > 4 a2 + 12, a2 < 3.
  const proofs::Coefficients above{Q("51/16"), Q(2), Q(6), Q(2), Q(3)}, below{Q("45/16"), Q(2), Q(6), Q(2), Q(3)};
  CHECK_FALSE(proofs::is_stable(above));
  CHECK(proofs::is_stable(below));
  expect(at("nik22.n6.control-points.A", {{"a4", "3"}, {"eps", "1/16"}}), yes, yes);
}

void hermite_biehler_and_phase_claims_at_hand_derived_instances() {
  // s^2 + s + 1: U = 1 - x, V = 1. V'U - VU' = 1 > 0. The argument starts at pi/4, crosses the
  // imaginary axis once (x = 1) and tends to pi = n pi / 2, past the printed pi (n - 1) / 2.
  expect(at("nik23.hb-phase.monotone", {{"n", "2"}}), yes, yes);
  expect(at("nik23.hb-phase.range", {{"n", "2"}}), yes, no);
  expect(at("nik23.hb-phase.range.corrected", {{"n", "2"}}), yes, yes);
  expect(at("nik23.thm3_3.hb.necessary", {{"n", "2"}}), yes, yes);
  expect(at("nik23.thm3_3.phase", {{"n", "2"}}), yes, yes);
  // flip = 1: s^2 - s + 1, unstable, with U = 1 - x as before and V = -1 (no roots), U(0) > 0:
  // the printed conditions hold; the corrected ones ask V(0) = a1 > 0.
  expect(at("nik23.thm3_3.hb.sufficient", {{"n", "2"}, {"flip", "1"}}), yes, no);
  expect(at("nik23.thm3_3.hb.corrected", {{"n", "2"}, {"flip", "1"}}), no, no);
}

// The claims stated as data carry their hand-derived instances in their own file
// ([[checks]], each with its derivation): every one of them is checked here.
void data_claims_at_their_own_instances() {
  for (const auto& c : proofs::catalogue()) {
    if (!c.parts) continue;
    INFO(c.id);
    CHECK_FALSE(c.parts->checks.empty());  // a data claim comes with its instances
    for (const auto& check : c.parts->checks) {
      INFO(check.params << ": " << check.derivation);
      const proofs::Claim& instance = c.parts->instance_for(check.params);
      expect(instance.evaluate(proofs::parse_point(instance, check.params, "[[checks]]")), check.hypothesis,
             check.conclusion);
    }
    if (!c.parts->checks.empty()) g_checked.insert(c.id);
  }
}

void the_free_coefficient_s_complex_region_at_hand_derived_instances() {
  // n = 2, Q = s^2 + s (factors b1 = c1 = 1, z scaled by P(0) = 1): z + Q is Hurwitz iff
  // v^2 < a1^2 u (from Re sqrt(a1^2 - 4z) < a1): 1 +- 9/10 i inside, 1 + 11/10 i outside.
  expect(at("nik23.free-coefficient", {{"n", "2"}, {"u1", "1"}, {"v1", "9/10"}, {"u2", "1"}, {"v2", "-9/10"},
                                       {"t", "1/2"}}),
         yes, yes);
  expect(at("nik23.free-coefficient", {{"n", "2"}, {"u1", "1"}, {"v1", "11/10"}, {"u2", "1"}, {"v2", "0"},
                                       {"t", "1/2"}}),
         no, yes);
  // n = 3, Q = s^3 + 2 s^2 + 2 s ((s + 1)(s^2 + s + 1) - 1): the boundary is u = 2 w^2,
  // v = w^3 - 2 w, a loop over |w| < sqrt 2 whose turning X'Y'' - Y'X'' = 12 w^2 + 8 never changes
  // sign. At u = 2 (w = 1) the loop spans |v| < 1: 2 + 9/10 i is stable, 2 + 11/10 i is not.
  expect(at("nik23.free-coefficient", {{"n", "3"}, {"u1", "2"}, {"v1", "9/10"}, {"u2", "2"}, {"v2", "11/10"},
                                       {"t", "0"}}),
         no, yes);
  expect(at("nik23.free-coefficient", {{"n", "3"}, {"u1", "2"}, {"v1", "9/10"}, {"u2", "2"}, {"v2", "-9/10"},
                                       {"t", "1"}}),
         yes, yes);
}

// The oscillation degree max |Im| / -Re of a polynomial's roots (companion matrix, Eigen):
// an independent floating view of what the adaptation claims decide exactly.
double oscillation_degree(const std::vector<double>& a) {
  double m = 0;
  for (const auto& z : stabgeom::geom::companion_roots(a)) m = z.real() >= 0 ? INFINITY : std::max(m, std::abs(z.imag()) / -z.real());
  return m;
}

void applied_claims_at_hand_derived_instances() {
  // (1.9) is the numerator of 1 + L(s) over Mw at every point (a polynomial identity).
  expect(at("nik22.roll.coefficients", {{"rho", "1"}, {"V", "100"}, {"J", "1000000"}, {"k_gamma", "5"},
                                        {"k_omega", "7"}, {"T1", "1/10"}, {"T2", "1/20"}}),
         yes, yes);
  // H = 0: rho = 1.2250000 (p0 / (R T0)); (2.4) gives 1.225 * 0.9957: error 0.43 % <= 1 %.
  // H = 12 km: rho = 0.311938 (bc, GOST formulas); (2.4) = 1.225 * 0.2612 = 0.31997: 2.57 %.
  expect(at("nik22.roll.atmosphere", {{"H", "0"}}), yes, yes);
  expect(at("nik22.roll.atmosphere", {{"H", "12000"}}), yes, no);
  // H = 11 km: a = 295.154 (T = 216.7735 K); (2.5) = 340.3 (1 - 0.1363 * 11/12) = 297.78: 0.89 %.
  expect(at("nik22.roll.atmosphere.sound", {{"H", "11000"}}), yes, yes);
  // h = 0: Y = 1 against 0.9957 (0.43 %); h = 1: Y = 0.06 against 0.2612 * 0.8637 = 0.2256 (73 %).
  expect(at("nik22.roll.approximations", {{"h", "0"}}), yes, yes);
  expect(at("nik22.roll.approximations", {{"h", "1"}}), yes, no);
  // h = 0: 0.9884 against 0.9957 (0.73 %); h = 1: 0.0459 against 0.2612 * 0.1478 = 0.0386 (19 %).
  expect(at("nik22.roll.approximations.product", {{"h", "0"}}), yes, yes);
  expect(at("nik22.roll.approximations.product", {{"h", "1"}}), yes, no);
  // B0 = 340.3 * 0.2358 / (57.7 * 0.408) = 3.4086, B1 = 0.4037; twice B0 is 6.817, not 3.41.
  expect(at("nik22.roll.example-constants", {}), yes, yes);
  expect(at("nik22.roll.example-constants.b0-from-1.9", {}), yes, no);
  // The example point, jx = 1, T1 = T2 = 0.1 (roll_channel_test derives the gains):
  // reduced plant 0.0499391 s^4 + 1.00878 s^3 + 5.19391 s^2 + 24.7016 s + 12.7256, Hurwitz
  // (Delta3 = 129.42 - 12.95 - 30.47 > 0) but with a pair at |Im/Re| > 1.732.
  const std::map<std::string, std::string> example = {{"jx", "1"}, {"T1", "1/10"}, {"T2", "1/10"}};
  CHECK(oscillation_degree({12.7256, 24.7016, 5.19391, 1.00878, 0.0499391}) > 1.732);
  expect(at("nik22.roll.adaptation.example", example), yes, no);
  // With 0.14 in (4.8): a1 = 3.41 (1 - 0.14 h) M k_omega + 1 with k_omega = 9.96032 * (1 - 0.4 h)
  // / (1 - 0.14 h): a1 = 2.37961 * 9.96032 * 0.66667 / 0.88333 + 1 = 18.888.
  CHECK(oscillation_degree({12.7256, 18.888, 5.19391, 1.00878, 0.0499391}) < 1.732);
  expect(at("nik22.roll.adaptation.corrected", {{"M", "79/100"}, {"h", "5/6"}, {"jx", "1"}, {"T1", "1/10"},
                                                {"T2", "1/10"}}),
         yes, yes);
  expect(at("nik22.roll.adaptation", {{"M", "79/100"}, {"h", "5/6"}, {"jx", "1"}, {"T1", "1/10"}, {"T2", "1/10"}}),
         yes, no);
  // The physical plant there: V = 0.79 * 299.532, ratio (2/l)(m_delta/m_omega) V = 4.7402,
  // a0 = 25.350, a1 = 48.215; T_omega = 1.7197 s, a2 = 1.9197, a3 = 0.35394, a4 = 0.017197:
  // Delta3 = 32.761 - 3.176 - 39.977 < 0, unstable.
  expect(at("nik22.roll.adaptation.physical.example", example), yes, no);
  expect(at("nik22.roll.adaptation.physical", {{"M", "79/100"}, {"h", "5/6"}, {"jx", "1"}, {"T1", "1/10"},
                                               {"T2", "1/10"}}),
         yes, no);
  // All three corrections at the same point: T_omega estimate 0.4 / 0.79 / (x_rho (1 - 0.1363 h))
  // = 1.7107 (x_rho = 0.33412, 1 - 0.1136 = 0.88642), close to the true 1.7197, and gains halved.
  expect(at("nik22.roll.adaptation.physical.corrected", {{"M", "79/100"}, {"h", "5/6"}, {"jx", "1"},
                                                         {"T1", "1/10"}, {"T2", "1/10"}}),
         yes, yes);
  // Radial correction: s + 30 is Hurwitz; (6) = 0.1/30 + 0.01 = 1/75 rad = 0.76394 deg > 0.76.
  expect(at("gk23.radial", {{"K", "30"}, {"domega", "1/10"}, {"da", "1/100"}}), yes, yes);
  expect(at("gk23.radial.time-constant", {}), yes, yes);  // 180 / (30 pi) = 1.90986
  expect(at("gk23.radial.static-error", {}), yes, no);
  expect(at("gk23.radial.static-error.rounded", {}), yes, yes);
  expect(at("gk23.radial.oscillation", {{"K", "175"}}), yes, no);  // one real root, -175 pi / 180
  // s^2 + Kd s + g k / R: Kd = 0 is not stable and not all positive (the iff holds); Kd = 1/200,
  // k = 1 both; k = -1 neither.
  expect(at("gk23.integral", {{"Kd", "0"}, {"k", "1"}}), yes, yes);
  expect(at("gk23.integral", {{"Kd", "1/200"}, {"k", "1"}}), yes, yes);
  expect(at("gk23.integral", {{"Kd", "1/200"}, {"k", "-1"}}), yes, yes);
  // 2 pi sqrt(6.4e6 / 9.80665) = 5075.9 s = 84.60 min; with R = 6.371e6: 84.36 min.
  expect(at("gk23.integral.schuler", {}), yes, no);
  expect(at("gk23.integral.schuler.mean-radius", {}), yes, yes);
  // (13) as printed: e'(0) = Kc domega = domega / 6.4e6 at k = 1, not domega.
  expect(at("gk23.integral.response", {{"k", "1"}, {"dA", "1/100"}, {"domega", "1/10000"}}), yes, no);
  expect(at("gk23.integral.response.corrected", {{"k", "1"}, {"dA", "1/100"}, {"domega", "1/10000"}}), yes, yes);
}

}  // namespace

TEST_CASE("applied claims (roll channel, vertical gyro) at hand-derived instances", "[proofs][instances]") { applied_claims_at_hand_derived_instances(); }
TEST_CASE("coefficient-plane claims at hand-derived instances", "[proofs][instances]") { coefficient_plane_claims_at_hand_derived_instances(); }
TEST_CASE("n = 5 D-curve claims at hand-derived instances", "[proofs][instances]") { n_5_d_curve_claims_at_hand_derived_instances(); }
TEST_CASE("n = 6 claims at hand-derived instances", "[proofs][instances]") { n_6_claims_at_hand_derived_instances(); }
TEST_CASE("auxiliary-polynomial claims at hand-derived instances", "[proofs][instances]") { auxiliary_polynomial_claims_at_hand_derived_instances(); }
TEST_CASE("Hermite-Biehler and phase claims at hand-derived instances", "[proofs][instances]") { hermite_biehler_and_phase_claims_at_hand_derived_instances(); }
TEST_CASE("the free coefficient's complex region at hand-derived instances", "[proofs][instances]") { the_free_coefficient_s_complex_region_at_hand_derived_instances(); }
TEST_CASE("the data claims at the instances their files derive", "[proofs][instances]") { data_claims_at_their_own_instances(); }

TEST_CASE("every catalogue id is checked at a hand-derived instance", "[proofs][instances][coverage]") {
  // Every group again (ctest runs each test case in a process of its own).
  coefficient_plane_claims_at_hand_derived_instances();
  n_5_d_curve_claims_at_hand_derived_instances();
  n_6_claims_at_hand_derived_instances();
  auxiliary_polynomial_claims_at_hand_derived_instances();
  hermite_biehler_and_phase_claims_at_hand_derived_instances();
  the_free_coefficient_s_complex_region_at_hand_derived_instances();
  applied_claims_at_hand_derived_instances();
  data_claims_at_their_own_instances();
  std::string missing;
  for (const auto& c : proofs::catalogue())
    if (!g_checked.count(c.id)) missing += c.id + " ";
  // Not derived by hand: the components of nik23.sec2a.disconnected's section (its
  // counterexample is replayed by the regression test), the non-convexity of
  // nik23.sec2b.nonconvex (region_geometry_test decides the same section with a5 = 1/2 and
  // re-checks its certificate), and the trace on both sides of A1.
  CHECK(missing == "nik22.n6.control-points.A1 nik23.sec2a.disconnected nik23.sec2b.nonconvex ");
}
