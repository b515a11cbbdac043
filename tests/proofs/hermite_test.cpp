// The Hermite certificate (proofs/hermite.hpp): its exact pieces (the Bezout matrix, the
// minors, the Hurwitz determinants, the definiteness test), which conclusions it proves,
// that it proves nothing the exact evaluator finds false, and how judge_file_parts carries it.
#include <catch2/catch.hpp>

#include <string>

#include "geom/error.hpp"
#include "geom/hurwitz.hpp"
#include "proofs/catalogue/data_files.hpp"
#include "proofs/claim_file.hpp"
#include "proofs/hermite.hpp"
#include "proofs/positivity.hpp"
#include "proofs/verdict_json.hpp"
#include "tests/support/claim_text.hpp"

namespace proofs = stabgeom::proofs;
namespace hermite = stabgeom::proofs::hermite;
using stabgeom::Q;
using stabgeom::test::edited;
using stabgeom::test::without_scaling;

namespace {

// A constant, as a polynomial in no variable.
hermite::Poly c(long v) { return stabgeom::proofs::multivariate::constant(0, Q(v)); }
hermite::Matrix constants(const std::vector<std::vector<long>>& rows) {
  hermite::Matrix m;
  for (const auto& r : rows) {
    m.emplace_back();
    for (long v : r) m.back().push_back(c(v));
  }
  return m;
}

// A catalogue claim, under an id of its own (a file may not take a built-in id).
std::string catalogue_text(const std::string& file, const std::string& id) {
  for (const auto& f : proofs::builtin::data_files())
    if (f.name == file) return edited(std::string(f.text), "id = \"" + id + "\"", "id = \"t.claim\"");
  FAIL("no catalogue file " << file);
  return {};
}
std::string monotone_text() { return catalogue_text("nik23_hb_phase_monotone_fixed_degree.toml", "nik23.hb-phase.monotone.fixed-degree"); }

// In the variables a0, a1, a2 of P = s^3 + a2 s^2 + a1 s + a0: a_i, a constant, sums, products.
hermite::Poly a(unsigned i) {
  stabgeom::proofs::multivariate::Monomial m(3, 0);
  m[i] = 1;
  return {{m, Q(1)}};
}
hermite::Poly k3(long v) { return stabgeom::proofs::multivariate::constant(3, Q(v)); }
hermite::Poly operator*(const hermite::Poly& x, const hermite::Poly& y) { return stabgeom::proofs::multivariate::times(x, y); }
hermite::Poly operator-(const hermite::Poly& x, const hermite::Poly& y) { return stabgeom::proofs::multivariate::plus(x, y, -1); }

}  // namespace

TEST_CASE("the certificate's pieces are exact: Bezout matrix, minors, Hurwitz determinants", "[proofs][hermite]") {
  // (s + 1)^3: U = 1 - 3x, V = 3 - x; W = V'U - VU' = 8 = Bez(V, U); Delta = 3, 8, 8.
  const std::vector<hermite::Poly> u{c(1), c(-3)}, v{c(3), c(-1)};
  CHECK(hermite::bezout(v, u) == constants({{8}}));
  CHECK(hermite::bezout(u, v) == constants({{-8}}));
  CHECK(hermite::hurwitz_determinants({c(1), c(3), c(3), c(1)}) == std::vector<hermite::Poly>{c(3), c(8), c(8)});
  // (s^2 + s + 1)^2 = s^4 + 2s^3 + 3s^2 + 2s + 1: Delta = 2, 2*3 - 2*1 = 4, 2*4 - 2*2*1 = 4, 1*4.
  CHECK(hermite::hurwitz_determinants({c(1), c(2), c(3), c(2), c(1)}) == std::vector<hermite::Poly>{c(2), c(4), c(4), c(4)});
  // Symbolic, degree 3: Delta1 = a2, Delta2 = a1 a2 - a0, Delta3 = a0 Delta2; Bez(V, U) = Delta2.
  const hermite::Poly d2 = a(1) * a(2) - a(0);
  CHECK(hermite::hurwitz_determinants({a(0), a(1), a(2), k3(1)}) == std::vector<hermite::Poly>{a(2), d2, a(0) * d2});
  CHECK(hermite::bezout({a(1), k3(-1)}, {a(0), k3(0) - a(2)}) == hermite::Matrix{{d2}});
  // Leading minors of a 3 x 3 matrix: 2, 2*5 - 3*1 = 7, 2(45 - 48) - 3(9 - 42) + 4(8 - 35) = -15.
  CHECK(hermite::leading_minors(constants({{2, 3, 4}, {1, 5, 6}, {7, 8, 9}})) == std::vector<hermite::Poly>{c(2), c(7), c(-15)});
  CHECK(hermite::leading_minors(constants({{0, 1}, {1, 0}})) == std::vector<hermite::Poly>{{}, c(-1)});
  CHECK_THROWS_AS(hermite::leading_minors(hermite::Matrix(17, std::vector<hermite::Poly>(17))), std::length_error);
}

TEST_CASE("only a matrix whose nested minors are positive multiples of Hurwitz determinants is definite", "[proofs][hermite]") {
  const hermite::Poly d2 = a(1) * a(2) - a(0);
  const std::vector<hermite::Poly> delta{a(2), d2, a(0) * d2};
  const hermite::Poly zero;
  std::string why;
  CHECK(hermite::definite_by_hurwitz({{d2}}, delta, &why) == "trailing principal minors Delta(2)");
  CHECK(hermite::definite_by_hurwitz({{k3(2) * d2}}, delta, &why) == "trailing principal minors 2 Delta(2)");
  // diag(a0, Delta2): trailing minors Delta2, a0 Delta2 = Delta3.
  CHECK(hermite::definite_by_hurwitz({{a(0), zero}, {zero, d2}}, delta, &why) == "trailing principal minors Delta(2), Delta(3)");
  // diag(a2, 1/2): no trailing chain (1/2 is no multiple), a leading one: a2, a2/2.
  const hermite::Poly half = stabgeom::proofs::multivariate::constant(3, Q(1, 2));
  CHECK(hermite::definite_by_hurwitz({{a(2), zero}, {zero, half}}, delta, &why) == "leading principal minors Delta(1), 1/2 Delta(1)");
  // The Bezout matrix of U and V is minus that of V and U: never definite.
  CHECK_FALSE(hermite::definite_by_hurwitz({{zero - d2}}, delta, &why));
  CHECK(why == "its trailing principal minor of order 1 is no positive multiple of a Hurwitz determinant");
  // Leading a2 = Delta1, then a0 a2 - 1: no multiple; trailing a0: none.
  CHECK_FALSE(hermite::definite_by_hurwitz({{a(2), k3(1)}, {k3(1), a(0)}}, delta, &why));
  CHECK_FALSE(hermite::definite_by_hurwitz({{a(2), k3(1)}, {k3(2), a(0)}}, delta, &why));
  CHECK(why == "the matrix is not symmetric");
  CHECK_FALSE(hermite::definite_by_hurwitz({}, delta, &why));
  CHECK(why == "the Bezout matrix is empty");
}

TEST_CASE("the rate of the Hermite-Biehler curve has a Hermite certificate at every degree", "[proofs][hermite]") {
  const std::string kMonotone = monotone_text();
  const proofs::FileClaim f = proofs::load_claim_text(kMonotone, "nik23_hb_phase_monotone_fixed_degree.toml");
  REQUIRE(f.instances.size() == 7);  // n = 2 ... 8
  for (const auto& inst : f.instances) {
    REQUIRE(inst.parts.size() == 1);
    std::string why;
    const auto h = proofs::hermite_certificate(inst.parts.front(), &why);
    INFO(inst.label << ": " << why);
    REQUIRE(h);
    CHECK(h->gaps == 1);
    const long n = inst.families.front().second;
    CHECK(h->order == static_cast<std::size_t>(n / 2));
    CHECK_THAT(h->text, Catch::Contains("Bezout matrix of V and U") && Catch::Contains("Hurwitz's criterion") &&
                            Catch::Contains("not only in the box"));
    if (n == 8) CHECK_THAT(h->text, Catch::Contains("trailing principal minors Delta(1), Delta(3), Delta(5), Delta(7) of P"));
    if (n == 7) CHECK_THAT(h->text, Catch::Contains("trailing principal minors Delta(2), Delta(4), Delta(6) of P"));
  }
}

TEST_CASE("the certificate proves only Hermite's form of a polynomial that a hypothesis says is stable", "[proofs][hermite]") {
  // Without the frequency scale, which most of the mutants below do not keep.
  const std::string kMonotone = without_scaling(monotone_text());
  auto at7 = [](const std::string& text, std::string* why) {
    const proofs::FileClaim f = proofs::load_claim_text(text, "t.toml");
    for (const auto& inst : f.instances)
      if (inst.families.front().second == 7) return proofs::hermite_certificate(inst.parts.front(), why);
    FAIL("no n = 7");
    return std::optional<proofs::HermiteCertificate>{};
  };
  std::string why;
  // A positive multiple, written another way round: certified.
  REQUIRE(at7(edited(kMonotone, "conclusion = \"W(x) > 0\"", "conclusion = \"0 < 3*W(x)/2\""), &why));
  CHECK_THAT(at7(edited(kMonotone, "conclusion = \"W(x) > 0\"", "conclusion = \"0 < 3*W(x)/2\""), &why)->text, Catch::Contains("(c = 3/2, x the parameter x, v(x) = (1, x, ..., x^2)"));
  // Not the form: a shifted gap, a negative multiple, another polynomial.
  for (const char* conclusion : {"W(x) > 1", "W(x) < 0", "U(x)*V(x) > 0", "W(x) + x > 0"}) {
    INFO(conclusion);
    CHECK_FALSE(at7(edited(kMonotone, "conclusion = \"W(x) > 0\"", std::string("conclusion = \"") + conclusion + "\""), &why));
    CHECK_THAT(why, Catch::Contains("is no positive multiple of Hermite's form"));
  }
  CHECK_FALSE(at7(edited(kMonotone, "conclusion = \"W(x) > 0\"", "conclusion = \"W(x) == W(x)\""), &why));
  CHECK_THAT(why, Catch::StartsWith("an equation or inequation"));
  // No stable hypothesis, or that of another polynomial: nothing to take B from.
  CHECK_FALSE(at7(edited(kMonotone, "hypotheses = [\"stable(P)\", \"x > 0\"]", "hypotheses = [\"x > 0\"]"), &why));
  CHECK_THAT(why, Catch::StartsWith("no hypothesis says stable(P)"));
  CHECK_FALSE(at7(edited(kMonotone, "hypotheses = [\"stable(P)\", \"x > 0\"]", "hypotheses = [\"stable(P + s)\", \"x > 0\"]"), &why));
  CHECK_THAT(why, Catch::Contains("is no positive multiple of Hermite's form"));
  CHECK_FALSE(at7(edited(kMonotone, "hypotheses = [\"stable(P)\", \"x > 0\"]", "hypotheses = [\"stable(-P)\", \"x > 0\"]"), &why));
  CHECK_THAT(why, Catch::StartsWith("no hypothesis says stable(P)"));
}

TEST_CASE("a part with a Hermite certificate is proved by it, and a counterexample to it is a bug", "[proofs][hermite]") {
  const std::string kMonotone = monotone_text();
  const proofs::FileClaim f = proofs::load_claim_text(kMonotone, "nik23_hb_phase_monotone_fixed_degree.toml");
  auto sampled = [](const proofs::FileClaim::Part&) {
    proofs::Verdict v;
    v.verdict = proofs::Outcome::confirmed, v.strength = proofs::Strength::exact_instances, v.reason = "sampled";
    v.normalised = "a form";
    return v;
  };
  const proofs::Claim* worst = nullptr;
  const proofs::Verdict v = proofs::judge_file_parts(f, sampled, worst);
  CHECK(v.strength == proofs::Strength::proved);
  REQUIRE(v.parts.size() == 7);
  // n = 2: W = a1 > 0 is a positivity certificate's, which is tried first.
  CHECK(v.parts[0].backend == proofs::kPositivityCertificate);
  CHECK(v.parts[0].hermite.empty());
  for (std::size_t i = 1; i < v.parts.size(); ++i) {
    const auto& p = v.parts[i];
    INFO(p.label);
    CHECK(p.strength == proofs::Strength::proved);
    CHECK(p.backend == proofs::kHermiteCertificate);
    CHECK(p.encoding == "bezoutian");
    CHECK(p.normalised.empty());
    CHECK(p.positivity.empty());
    CHECK_THAT(p.reason, Catch::StartsWith("proved by the Hermite certificate, which needs no solver: ") &&
                             Catch::EndsWith("besides, the sampling and the provers: sampled"));
    CHECK_THAT(p.hermite, Catch::Contains("Bezout matrix"));
  }
  const proofs::Verdict back = proofs::verdict_from_json(*worst, proofs::to_json(*worst, v), &f);
  CHECK(back.hermite == v.hermite);
  REQUIRE(back.parts.size() == v.parts.size());
  CHECK(back.parts[6].hermite == v.parts[6].hermite);

  auto contradict = [](const proofs::FileClaim::Part&) {
    proofs::Verdict r;
    r.verdict = proofs::Outcome::refuted;
    return r;
  };
  CHECK_THROWS_AS(proofs::judge_file_parts(f, contradict, worst), stabgeom::InternalError);
}

TEST_CASE("an inequation is certified by a nonzero multiple of the form, of polynomials coefficient by coefficient", "[proofs][hermite]") {
  // Lemma 3.11: N = V-hat U-hat' - U-hat V-hat' <= 0 and N != 0 (not the zero polynomial), N = -W of P-hat.
  const std::string text = catalogue_text("nik23_lemma3_11_fixed_degree.toml", "nik23.lemma3_11.fixed-degree");
  const proofs::FileClaim f = proofs::load_claim_text(text, "t.toml");
  REQUIRE(f.instances.size() == 5);  // n = 4 ... 8
  for (const auto& inst : f.instances) {
    std::string why;
    const auto h = proofs::hermite_certificate(inst.parts.front(), &why);
    INFO(inst.label << ": " << why);
    REQUIRE(h);
    CHECK(h->gaps == 2);
    CHECK(h->inequations == 1);
    CHECK_THAT(h->text, Catch::Contains("L != R (of polynomials in s: coefficient by coefficient)") &&
                            Catch::Contains("for the hypothesis stable(H); B's trailing principal minors") &&
                            Catch::Contains("for every stable H,"));
  }
  auto at8 = [&](const std::string& conclusion, std::string* why) {
    const proofs::FileClaim g =
        proofs::load_claim_text(edited(text, "conclusion = [\"N(x) <= 0\", \"N != 0\"]", "conclusion = " + conclusion), "t.toml");
    return proofs::hermite_certificate(g.instances.back().parts.front(), why);
  };
  std::string why;
  // Either sign: -N is the form, N its negative; at a point x too.
  for (const char* ok : {"\"N != 0\"", "\"0 != -N\"", "\"N(x) != 0\"", "\"-2*N(x) >= 0\""}) {
    INFO(ok);
    const auto h = at8(ok, &why);
    INFO(why);
    CHECK(h);
  }
  for (const char* bad : {"\"N + 1 != 0\"", "\"N*N != 0\"", "\"N(x) + x != 0\"", "\"N(x) >= 0\""}) {
    INFO(bad);
    CHECK_FALSE(at8(bad, &why));
    CHECK_THAT(why, Catch::Contains("multiple of Hermite's form"));
  }
  CHECK_FALSE(at8("\"N == 0\"", &why));
  CHECK_THAT(why, Catch::StartsWith("a comparison of polynomials") || Catch::StartsWith("an equation"));
}

TEST_CASE("Hermite-Biehler's necessity is certified: the roots of U and V, the coefficients, the rate in omega", "[proofs][hermite]") {
  struct Form {
    const char* file;
    const char* id;
    std::size_t degrees, gaps, predicates;
  };
  // n = 2 ... 7 or 8: every conjunct certified at every degree, U(0) > 0 (and V(0) > 0) by
  // the coefficients, M(x) > 0 by the rate, the rest by the roots.
  for (const Form& c : {Form{"nik23_thm3_3_hb_necessary_fixed_degree.toml", "nik23.thm3_3.hb.necessary.fixed-degree", 6, 1, 5},
                        Form{"nik23_thm3_3_phase_fixed_degree.toml", "nik23.thm3_3.phase.fixed-degree", 7, 2, 4},
                        Form{"nik23_hb_phase_range_corrected_fixed_degree.toml", "nik23.hb-phase.range.corrected.fixed-degree", 7, 3, 4}}) {
    const proofs::FileClaim f = proofs::load_claim_text(catalogue_text(c.file, c.id), "t.toml");
    REQUIRE(f.instances.size() == c.degrees);
    for (const auto& inst : f.instances) {
      std::string why;
      const auto h = proofs::hermite_certificate(inst.parts.front(), &why);
      INFO(c.id << " " << inst.label << ": " << why);
      REQUIRE(h);
      CHECK(h->gaps == c.gaps);
      CHECK(h->predicates == c.predicates);
      CHECK_THAT(h->text, Catch::Contains("so every root of U and of V is real and simple (Hermite)") &&
                              Catch::Contains("Stodola's condition") && Catch::EndsWith("whatever the other hypotheses"));
      if (c.predicates == 5) CHECK_THAT(h->text, Catch::Contains("U(t1) < 0 < U(0) = a0"));
      if (c.gaps == 2) CHECK_THAT(h->text, Catch::Contains("B0 the ") && Catch::Contains("Bezout matrix of x V and U"));
    }
  }
  // n = 8 of the phase form: B0 (of x V and U) has the even Hurwitz determinants, B the odd ones.
  const std::string phase = catalogue_text("nik23_thm3_3_phase_fixed_degree.toml", "nik23.thm3_3.phase.fixed-degree");
  {
    const proofs::FileClaim f = proofs::load_claim_text(phase, "t.toml");
    const auto h = proofs::hermite_certificate(f.instances.back().parts.front());
    REQUIRE(h);
    CHECK(h->order == 4);
    CHECK_THAT(h->text, Catch::Contains("B0's trailing principal minors Delta(2), Delta(4), Delta(6), Delta(8) and B's trailing "
                                        "principal minors Delta(1), Delta(3), Delta(5), Delta(7) of P"));
  }
  // Teeth, at n = 6: each mutant conjunct is refused with its reason (most of them are false).
  // Without the [scaling] block, which mutants that change the weights would fail at load.
  const std::string unscaled = without_scaling(phase);
  const std::string conclusion =
      "conclusion = [\"U(0) > 0\", \"real_simple_roots(U)\", \"stable(U(-s))\", \"real_simple_roots(V)\", \"stable(V(-s))\", \"M(x) > 0\"]";
  REQUIRE(phase.find(conclusion) != std::string::npos);
  auto at6 = [&](const std::string& edit, const std::string& by, std::string* why) {
    const proofs::FileClaim g = proofs::load_claim_text(edited(unscaled, edit, by), "t.toml");
    for (const auto& inst : g.instances)
      if (inst.families.front().second == 6) return proofs::hermite_certificate(inst.parts.front(), why);
    FAIL("no n = 6");
    return std::optional<proofs::HermiteCertificate>{};
  };
  std::string why;
  // Nonzero multiples and both orders of interlaced are the same statements.
  for (const char* ok : {"\"real_simple_roots(-2*U)\"", "\"stable(3*V(-s))\"", "\"interlaced(U, V)\"", "\"interlaced(s*V, U)\"",
                         "\"interlaced(V, -U)\"", "\"2*M(x) > 0\"", "\"V(0) > 0\"", "\"M(x) != 0\""}) {
    INFO(ok);
    const auto h = at6(conclusion, std::string("conclusion = ") + ok, &why);
    INFO(why);
    CHECK(h);
  }
  for (const char* bad : {"\"real_simple_roots(U + 1)\"", "\"real_simple_roots(U*V)\"", "\"stable(U)\"", "\"stable(U(-s) + 1)\"",
                          "\"interlaced(V, s*U)\"", "\"interlaced(U, s*s*V)\"", "\"rhp_roots(U) == 0\""}) {
    INFO(bad);
    CHECK_FALSE(at6(conclusion, std::string("conclusion = ") + bad, &why));
    CHECK_THAT(why, Catch::Contains("root predicate") || Catch::Contains("an equation"));
  }
  for (const char* bad : {"\"U(0) > 1\"", "\"U(1) > 0\"", "\"M(x) - x > 0\""}) {
    INFO(bad);
    CHECK_FALSE(at6(conclusion, std::string("conclusion = ") + bad, &why));
    CHECK_THAT(why, Catch::Contains("is no positive multiple of Hermite's form"));
  }
  // The rate with 1 for its 2: U V + x W is no multiple of it.
  CHECK_FALSE(at6("M = \"U*V + 2*s*(diff(V)*U - V*diff(U))\"", "M = \"U*V + s*(diff(V)*U - V*diff(U))\"", &why));
  CHECK_THAT(why, Catch::Contains("M(x) > 0") && Catch::Contains("is no positive multiple of Hermite's form"));
  // The rate needs x >= 0: over a box that lets x be negative it is refused.
  const proofs::FileClaim g =
      proofs::load_claim_text(edited(edited(unscaled, "x = [0, 65536]", "x = [-1, 65536]"), "\"x > 0\"", "\"x > -1\""), "t.toml");
  CHECK_FALSE(proofs::hermite_certificate(g.instances.back().parts.front(), &why));
  CHECK_THAT(why, Catch::Contains("M(x) > 0"));
  // Without stable(P), or with another polynomial stable, the roots are not U's.
  CHECK_FALSE(at6("hypotheses = [\"stable(P)\", \"x > 0\"]", "hypotheses = [\"stable(P + 1)\", \"x > 0\"]", &why));
}

TEST_CASE("a segment between two stable polynomials that differ in a0 and a1 is certified stable", "[proofs][hermite]") {
  // The generic polynomial's chain is Lienard-Chipart's Delta(d - 1), Delta(d - 3), ...
  std::string why;
  CHECK(hermite::lienard_chipart_chain(8, Q(1), &why) == "trailing principal minors Delta(1), Delta(3), Delta(5), Delta(7)");
  CHECK(hermite::lienard_chipart_chain(7, Q(1), &why) == "trailing principal minors Delta(2), Delta(4), Delta(6)");
  for (std::size_t d = 2; d <= 8; ++d) CHECK(hermite::lienard_chipart_chain(d, Q(3), &why));
  CHECK_FALSE(hermite::lienard_chipart_chain(4, Q(-1), &why));
  CHECK_FALSE(hermite::lienard_chipart_chain(1, Q(1), &why));

  // Theorem 3.1's fixed-degree form, n = 3 ... 8.
  const std::string text = catalogue_text("nik23_thm3_1_fixed_degree.toml", "nik23.thm3_1.fixed-degree");
  const proofs::FileClaim f = proofs::load_claim_text(text, "t.toml");
  REQUIRE(f.instances.size() == 6);
  for (const auto& inst : f.instances) {
    const auto h = proofs::hermite_certificate(inst.parts.front(), &why);
    INFO(inst.label << ": " << why);
    REQUIRE(h);
    CHECK(h->gaps == 0);
    CHECK(h->predicates == 1);
    CHECK_THAT(h->text, Catch::StartsWith("the segment predicates stable(t*P + (1 - t)*Q) are of R = t P + (1 - t) Q") &&
                            Catch::Contains("identically t B_P + (1 - t) B_Q") && Catch::Contains("Lienard-Chipart's criterion") &&
                            !Catch::Contains("root predicates"));
  }
  // Teeth, at n = 6, without the [scaling] block (mutants that change the weights fail at load).
  const std::string unscaled = without_scaling(text);
  auto at6 = [&](const std::string& edit, const std::string& by) {
    const proofs::FileClaim g = proofs::load_claim_text(edited(unscaled, edit, by), "t.toml");
    for (const auto& inst : g.instances)
      if (inst.families.front().second == 6) return proofs::hermite_certificate(inst.parts.front(), &why);
    FAIL("no n = 6");
    return std::optional<proofs::HermiteCertificate>{};
  };
  CHECK(at6("conclusion = \"stable(t*P + (1 - t)*Q)\"", "conclusion = \"stable((1 - t)*Q + t*P)\""));
  CHECK(at6("conclusion = \"stable(t*P + (1 - t)*Q)\"", "conclusion = \"stable(2*(t*P + (1 - t)*Q))\""));
  // Beyond the segment (t up to 2), another polynomial, one hypothesis, a difference in a2: refused.
  CHECK_FALSE(at6("t = { range = [0, 1], linear = true }", "t = { range = [0, 2], linear = true }"));
  CHECK_FALSE(at6("conclusion = \"stable(t*P + (1 - t)*Q)\"", "conclusion = \"stable(t*P + (1 - t)*Q + s)\""));
  CHECK_FALSE(at6("hypotheses = [\"stable(P)\", \"stable(Q)\"]", "hypotheses = [\"stable(P)\"]"));
  CHECK_FALSE(at6("Q = \"A + y1*s + y0\"", "Q = \"A + y1*s + y0 + s^2/2\""));
  CHECK_THAT(why, Catch::Contains("its Bezout matrix is not t B_P + (1 - t) B_Q"));
}

TEST_CASE("Statement 3.6 from its lemma: the roots of U-hat and V-hat are certified where P-hat is stable", "[proofs][hermite]") {
  // lemma = "stable(H)" (Lemma 3.2's necessity, P-hat = H): the part "from the lemma" has H's
  // stability among its hypotheses, and U-hat, V-hat are H's U and V, so the certificate reads
  // Hermite's two lines on H's Bezout matrix at every degree; the lemma part itself (stable(P)
  // => stable(H)) is certified over P's root gaps (the next test case).
  const std::string text = catalogue_text("nik23_stmt3_6_fixed_degree.toml", "nik23.stmt3_6.fixed-degree");
  const proofs::FileClaim f = proofs::load_claim_text(text, "t.toml");
  REQUIRE(f.instances.size() == 6);  // n = 4 ... 9
  for (const auto& inst : f.instances) {
    REQUIRE(inst.parts.size() == 2);
    CHECK(inst.parts[0].label == inst.label + ", lemma");
    const auto lemma = proofs::hermite_certificate(inst.parts[0]);
    REQUIRE(lemma);
    CHECK_THAT(lemma->text, Catch::Contains("stable(H) over Hermite-Biehler's root parametrisation of P"));
    std::string why;
    const auto h = proofs::hermite_certificate(inst.parts[1], &why);
    INFO(inst.label << ": " << why);
    REQUIRE(h);
    CHECK(h->predicates == 5);  // two real_simple_roots, two stable(...(-s)), interlaced
    CHECK(h->gaps == 1);        // Uh(0) > 0: a coefficient of H
    CHECK_THAT(h->text, Catch::Contains("of nonzero multiples of U and V (U(-s), V(-s)) of H"));
  }
  // Teeth: the lemma of another polynomial, or none, certifies nothing; the lemma part then
  // asks the provers alone.
  // (Without the [scaling] block, which H + 1 breaks: that is refused at load.)
  std::string why;
  const std::string unscaled = without_scaling(text);
  const proofs::FileClaim other = proofs::load_claim_text(edited(unscaled, "lemma = \"stable(H)\"", "lemma = \"stable(H + 1)\""), "t.toml");
  CHECK_FALSE(proofs::hermite_certificate(other.instances.back().parts[1], &why));
  CHECK_THAT(why, Catch::Contains("root predicate"));
  const proofs::FileClaim none = proofs::load_claim_text(edited(text, "lemma = \"stable(H)\"\n", ""), "t.toml");
  REQUIRE(none.instances.back().parts.size() == 1);
  CHECK_FALSE(proofs::hermite_certificate(none.instances.back().parts[0]));
}

namespace {

// The value of a polynomial in the gaps at rational gaps.
Q at(const hermite::Poly& p, const std::vector<Q>& x) {
  Q sum(0);
  for (const auto& [m, c] : p) {
    Q term = c;
    for (std::size_t i = 0; i < m.size(); ++i)
      for (unsigned e = 0; e < m[i]; ++e) term *= x[i];
    sum += term;
  }
  return sum;
}

std::vector<Q> coefficients_at(const std::vector<hermite::Poly>& a, const std::vector<Q>& x) {
  std::vector<Q> out;
  for (const auto& p : a) out.push_back(at(p, x));
  return out;
}

}  // namespace

TEST_CASE("Hermite-Biehler's root parametrisation: E and O from alternating roots, stable at every gap", "[proofs][hermite]") {
  namespace mv = stabgeom::proofs::multivariate;
  // d = 4, gaps 1, 1, 1, a3 = 2: roots 1 < 2 < 3, E = (x + 1)(x + 3), O = 2 (x + 2).
  CHECK(coefficients_at(hermite::hermite_biehler_roots(4, mv::constant(3, Q(1)), mv::constant(3, Q(2)), 3), {Q(1), Q(1), Q(1)}) ==
        std::vector<Q>{Q(3), Q(4), Q(4), Q(2), Q(1)});
  // d = 5, gaps 1, 1, 1, 1, a4 = 3: roots 1 < 2 < 3 < 4, E = 3 (x + 1)(x + 3), O = (x + 2)(x + 4).
  CHECK(coefficients_at(hermite::hermite_biehler_roots(5, mv::constant(4, Q(1)), mv::constant(4, Q(3)), 4),
                        {Q(1), Q(1), Q(1), Q(1)}) == std::vector<Q>{Q(9), Q(8), Q(12), Q(6), Q(3), Q(1)});
  // At every positive gap the polynomial is stable (Hermite-Biehler's sufficiency, the exact
  // root count), and a gap that reorders the roots makes it unstable.
  for (std::size_t d = 2; d <= 8; ++d) {
    const std::vector<hermite::Poly> a = hermite::hermite_biehler_roots(d, mv::constant(d - 1, Q(1)), mv::constant(d - 1, Q(5, 2)), d - 1);
    REQUIRE(a.size() == d + 1);
    for (int trial = 0; trial < 5; ++trial) {
      std::vector<Q> g;
      for (std::size_t j = 0; j + 1 < d; ++j) g.push_back(Q(static_cast<long>(1 + (7 * j + 3 * static_cast<std::size_t>(trial)) % 11), 1 + trial));
      INFO("d = " << d << ", trial " << trial);
      CHECK(stabgeom::geom::count_roots_rational(stabgeom::geom::Polynomial(coefficients_at(a, g))).is_hurwitz());
      if (d >= 3) {
        g[1] = Q(-1, 2) - g[0];  // s_1 = t_1 - 1/2 < t_1: out of order
        CHECK_FALSE(stabgeom::geom::count_roots_rational(stabgeom::geom::Polynomial(coefficients_at(a, g))).is_hurwitz());
      }
    }
  }
}

TEST_CASE("a polynomial inequality or stable(R) in a stable P's coefficients is certified over P's root gaps", "[proofs][hermite]") {
  // Lemma 3.2's necessity (P stable => P-hat stable) at n = 3 ... 9: over the gaps, P-hat's
  // coefficients and Lienard-Chipart's determinants have only positive terms.
  const proofs::FileClaim lemma = proofs::load_claim_text(
      catalogue_text("nik23_lemma3_2_necessary_fixed_degree.toml", "nik23.lemma3_2.necessary.fixed-degree"), "t.toml");
  REQUIRE(lemma.instances.size() == 7);  // n = 3 ... 9
  for (const auto& inst : lemma.instances) {
    std::string why;
    const auto h = proofs::hermite_certificate(inst.parts.front(), &why);
    INFO(inst.label << ": " << why);
    REQUIRE(h);
    CHECK(h->predicates == 1);
    CHECK_THAT(h->text, Catch::Contains("stable(H) over Hermite-Biehler's root parametrisation of P"));
  }
  const auto n8 = proofs::hermite_certificate(lemma.instances[5].parts.front());
  CHECK_THAT(n8->text, Catch::Contains("of degree 8") && Catch::Contains("of 7 gaps g > 0") &&
                           Catch::Contains("H's coefficients and its determinants Delta(5), Delta(3), Delta(1)") &&
                           Catch::Contains("(at most 233)") && Catch::Contains("of 7 gaps g > 0 and a7 > 0 a variable too"));

  // Statement 3.7's lemma has the region for its hypothesis (some (a0, a1) makes P stable):
  // P there, with a0 and a1 as two more variables, is a stable polynomial, and H involves
  // neither.
  const proofs::FileClaim s37 =
      proofs::load_claim_text(catalogue_text("nik23_stmt3_7_fixed_degree.toml", "nik23.stmt3_7.fixed-degree"), "t.toml");
  REQUIRE(s37.instances.size() == 6);  // n = 4 ... 9
  for (const auto& inst : s37.instances) {
    REQUIRE(inst.parts.size() == 2);
    const auto h = proofs::hermite_certificate(inst.parts.front());
    INFO(inst.parts.front().label);
    REQUIRE(h);
    CHECK_THAT(h->text, Catch::Contains("root parametrisation of P at a stable point of its plane (not region_empty(P))"));
  }
  // Teeth: the truncation of P again (stable at n = 4, 5, not at n = 6), from the region.
  const std::string region_text = edited(
      edited(edited(catalogue_text("nik23_stmt3_7_fixed_degree.toml", "nik23.stmt3_7.fixed-degree"), "lemma = \"stable(H)\"\n", ""),
             "conclusion = [\"real_simple_roots(Uh)\", \"stable(Uh(-s))\", \"real_simple_roots(Vh)\", \"stable(Vh(-s))\"]",
             "conclusion = \"stable(T)\""),
      "[plane]", "T = \"s^(n - 2) + sum(a[k]*s^(k - 2), k, 2, n - 1)\"\n\n[plane]");
  const proofs::FileClaim truncated = proofs::load_claim_text(region_text, "t.toml");
  CHECK(proofs::hermite_certificate(truncated.instances[0].parts.front()));  // n = 4
  CHECK(proofs::hermite_certificate(truncated.instances[1].parts.front()));  // n = 5
  CHECK_FALSE(proofs::hermite_certificate(truncated.instances[2].parts.front()));  // n = 6

  // Kuznetsov-Nikolaev's inequalities over the coefficients, at every n of the form.
  const proofs::FileClaim kn = proofs::load_claim_text(
      catalogue_text("nik23_kuznetsov_nikolaev_fixed_degree.toml", "nik23.kuznetsov-nikolaev.fixed-degree"), "t.toml");
  std::size_t certified = 0;
  for (const auto& inst : kn.instances)
    for (const auto& part : inst.parts) {
      const auto h = proofs::hermite_certificate(part);
      INFO(part.label);
      REQUIRE(h);
      CHECK(h->gaps == 1);
      CHECK_THAT(h->text, Catch::Contains("over Hermite-Biehler's root parametrisation of P") && Catch::Contains("the gap R - L"));
      ++certified;
    }
  CHECK(certified == 21);  // n = 3 ... 8, k = 0 ... n - 3

  // Teeth: what is false is not certified. P's truncation sum a_k s^(k - 2) is stable at
  // n = 4, 5 and not at n = 6 (the exact evaluator's counterexample below).
  const std::string truncation = R"toml(id = "t.truncation"
statement = "s"
[parameters]
n = { range = [4, 6], integer = true }
a = { range = ["1/64", 64], indices = [0, "n - 1"] }
[polynomials]
P = "s^n + sum(a[k]*s^k, k, 0, n - 1)"
H = "s^(n - 2) + sum(a[k]*s^(k - 2), k, 2, n - 1)"
[claim]
hypotheses = "stable(P)"
conclusion = "stable(H)"
)toml";
  const proofs::FileClaim t = proofs::load_claim_text(truncation, "t.toml");
  REQUIRE(t.instances.size() == 3);
  CHECK(proofs::hermite_certificate(t.instances[0].parts.front()));
  CHECK(proofs::hermite_certificate(t.instances[1].parts.front()));
  std::string why;
  CHECK_FALSE(proofs::hermite_certificate(t.instances[2].parts.front(), &why));
  CHECK_THAT(why, Catch::Contains("over the root gaps of stable(P)") && Catch::Contains("has a term that is not positive"));
  const proofs::Claim& c6 = t.instances[2].parts.front().claim;
  const proofs::Evaluation e = c6.evaluate(proofs::parse_point(c6, "n=6,a[0]=2,a[1]=14,a[2]=39,a[3]=50,a[4]=27/2,a[5]=16/3", "test"));
  CHECK(e.violated());
  // A cubic is stable iff a0 < a1 a2 (Hurwitz), so a0 comes as close to a1 a2 as one likes:
  // 4 a0 < a1 a2 is false and not certified. Nor is a gap in a parameter that is no
  // coefficient of P, or in a coefficient that is no multiple of one parameter.
  const std::string kn_text = R"toml(id = "t.kn"
statement = "s"
[parameters]
a = { range = ["1/64", 64], indices = [0, 2] }
w = [1, 2]
[polynomials]
P = "s^3 + a[2]*s^2 + a[1]*s + a[0]"
[claim]
hypotheses = "stable(P)"
conclusion = "a[0] < a[1]*a[2]"
)toml";
  CHECK(proofs::hermite_certificate(proofs::load_claim_text(kn_text, "t.toml").instances.front().parts.front()));
  CHECK_FALSE(proofs::hermite_certificate(
      proofs::load_claim_text(edited(kn_text, "a[0] < a[1]*a[2]", "4*a[0] < a[1]*a[2]"), "t.toml").instances.front().parts.front()));
  CHECK_FALSE(proofs::hermite_certificate(
      proofs::load_claim_text(edited(kn_text, "a[0] < a[1]*a[2]", "w*a[0] < a[1]*a[2]"), "t.toml").instances.front().parts.front(), &why));
  CHECK_THAT(why, Catch::Contains("w"));
  CHECK_FALSE(proofs::hermite_certificate(
      proofs::load_claim_text(edited(kn_text, "a[1]*s + a[0]", "(a[1] + 1)*s + a[0]"), "t.toml").instances.front().parts.front()));
}
