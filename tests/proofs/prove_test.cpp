// The decision procedure: theorems are proved (and confirmed by the other encoding),
// falsehoods refuted through models that the exact evaluator certifies, a timeout leaves
// the sampling verdict, a bad model is never a counterexample, and a disagreement between
// the encodings is an internal error.
#include <catch2/catch.hpp>

#include <filesystem>
#include <stdexcept>

#include "geom/error.hpp"
#include "proofs/claim_file.hpp"
#include "proofs/prove.hpp"

namespace proofs = stabgeom::proofs;
namespace solve = stabgeom::proofs::solve;

namespace {

proofs::FileClaim example(const std::string& name) {
  return proofs::load_claim_files({std::string(STABGEOM_EXAMPLES) + "/" + name}).front();
}

proofs::Verdict proved(const proofs::FileClaim& f, double timeout = 20, long budget = 50) {
  const proofs::Claim* worst = nullptr;
  return proofs::prove_file_claim(f, {timeout, 1, budget, 1}, worst);
}

proofs::FileClaim text(const std::string& params, const std::string& polynomials, const std::string& claim) {
  return proofs::load_claim_text("id = \"t.p\"\nstatement = \"s\"\n[parameters]\n" + params + "[polynomials]\n" + polynomials +
                                     "[claim]\n" + claim,
                                 "t.toml");
}

}  // namespace

TEST_CASE("theorems are proved, each part confirmed by the other encoding", "[proofs][prove]") {
  for (const char* name : {"routh_hurwitz_n3.toml", "routh_hurwitz_n4.toml", "midpoint_n2.toml", "sector_quadratic.toml",
                           "shifted_cubic.toml", "schur_quadratic.toml"}) {
    INFO(name);
    const auto v = proved(example(name));
    CHECK(v.verdict == "confirmed");
    CHECK(v.strength == "proved");
    for (const auto& p : v.parts) {
      INFO(p.label);
      CHECK(p.strength == "proved");
      CHECK(p.backend.rfind("z3 ", 0) == 0);
    }
    if (v.parts.empty()) CHECK(v.confirmation.rfind("confirmed by the ", 0) == 0);
  }
  // A product of stable polynomials (a quadratic and a linear factor) is stable, and back.
  const auto product = text("p = { range = [-4, 4], linear = true, indices = [0, 1] }\nr = { range = [-4, 4], linear = true }\n",
                            "P = \"s^2 + p[1]*s + p[0]\"\nR = \"s + r\"\n",
                            "conclusion = \"stable(P*R) iff (stable(P) and stable(R))\"\n");
  CHECK(proved(product).strength == "proved");
  // Kharitonov for cubics: the box of monic cubics l_k <= a_k <= u_k is stable when its
  // four Kharitonov polynomials are (t_k in [0, 1] picks the point of the box).
  const auto kharitonov = text(
      "l = { range = [\"1/4\", 4], indices = [0, 2] }\nw = { range = [0, 4], linear = true, indices = [0, 2] }\n"
      "t = { range = [0, 1], linear = true, indices = [0, 2] }\n",
      "P = \"s^3 + sum((l[k] + t[k]*w[k])*s^k, k, 0, 2)\"\n"
      "K1 = \"s^3 + l[0] + l[1]*s + (l[2] + w[2])*s^2\"\nK2 = \"s^3 + (l[0] + w[0]) + (l[1] + w[1])*s + l[2]*s^2\"\n"
      "K3 = \"s^3 + l[0] + (l[1] + w[1])*s + (l[2] + w[2])*s^2\"\nK4 = \"s^3 + (l[0] + w[0]) + l[1]*s + l[2]*s^2\"\n",
      "hypotheses = [\"stable(K1)\", \"stable(K2)\", \"stable(K3)\", \"stable(K4)\"]\nconclusion = \"stable(P)\"\n");
  CHECK(proved(kharitonov).strength == "proved");
}

TEST_CASE("falsehoods are refuted through models the exact evaluator certifies", "[proofs][prove]") {
  for (const char* name : {"midpoint_n3.toml", "routh_hurwitz_wrong.toml"}) {
    INFO(name);
    const auto f = example(name);
    const proofs::Claim* worst = nullptr;
    const auto v = proofs::prove_file_claim(f, {20, 1, 50, 1}, worst);
    REQUIRE(v.verdict == "refuted");
    REQUIRE(v.certificate);
    CHECK(worst->evaluate(v.certificate->point).violated());
    CHECK(v.method == "prove");
    CHECK(v.confirmation.rfind("re-checked by z3 as a ground formula", 0) == 0);
  }
}

TEST_CASE("where the procedure gives up, the sampling verdict stands and says so", "[proofs][prove]") {
  // Gauss-Lucas at degree 8 (four quadratic factors) is far beyond nlsat in a millisecond.
  const auto f = example("gauss_lucas.toml");
  const auto& part = f.instances.back().parts.front();  // e = 1, m = 4: degree 9
  const auto v = proofs::prove_part(part, {0.001, 1, 20, 1});
  CHECK(v.verdict == "confirmed");
  CHECK(v.strength == "exact-instances");
  CHECK(v.reason.find("the decision procedure did not decide it: lienard-chipart: unknown after") != std::string::npos);
}

TEST_CASE("a model that fails the exact check is not a counterexample", "[proofs][prove]") {
  // x^2 != 2 fails only at x = sqrt 2, which z3 finds as an algebraic number; its rational
  // rounding satisfies the claim, so the exact check refuses it and sampling decides.
  const auto f = text("x = { range = [1, 2], linear = true }\n", "P = \"s + x\"\n", "conclusion = \"x^2 != 2\"\n");
  const auto& part = f.instances.front().parts.front();
  const auto a = solve::prove_part(part, solve::Encoding::lienard_chipart, 20);
  CHECK(a.answer == solve::Answer::bad_model);
  CHECK(a.note.find("is not violated by the exact evaluation") != std::string::npos);
  const auto v = proofs::prove_part(part, {20, 1, 50, 1});
  CHECK(v.verdict == "confirmed");
  CHECK(v.strength == "exact-instances");
  CHECK_FALSE(v.certificate);
  CHECK(v.reason.find("bad-model") != std::string::npos);
}

TEST_CASE("a disagreement between the encodings is an internal error", "[proofs][prove]") {
  // Break one encoding so that it "proves" a false claim: the other finds a certified
  // counterexample, and the two answers together are an internal error.
  const auto f = example("midpoint_n3.toml");
  const auto& part = f.instances.front().parts.front();
  solve::break_encoding_for_tests(solve::Encoding::lienard_chipart);
  std::string message;
  try {
    proofs::prove_part(part, {20, 1, 50, 1});
  } catch (const std::logic_error& e) {  // what main reports as an internal error (exit 70)
    message = e.what();
  }
  solve::break_encoding_for_tests(std::nullopt);
  CHECK(message.find("two encodings disagree") != std::string::npos);
  const auto at = message.find("both inputs are in ");
  REQUIRE(at != std::string::npos);
  const std::filesystem::path saved = message.substr(at + 19);
  CHECK(std::filesystem::exists(saved / "lienard-chipart.smt2"));
  CHECK(std::filesystem::exists(saved / "routh.smt2"));
  std::filesystem::remove_all(saved);
  CHECK(proofs::prove_part(part, {20, 1, 50, 1}).verdict == "refuted");
}
