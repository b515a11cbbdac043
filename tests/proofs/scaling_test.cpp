// [scaling]: the invariance check (exact, at every instance), the normalised form the
// provers decide, and the declarations that must be refused.
#include <catch2/catch.hpp>

#include <random>
#include <string>

#include "geom/error.hpp"
#include "proofs/claim_file.hpp"
#include "proofs/prove.hpp"
#include "proofs/solve.hpp"
#include "proofs/verdict_json.hpp"
#include "tests/support/claim_text.hpp"

namespace proofs = stabgeom::proofs;
namespace solve = stabgeom::proofs::solve;
using stabgeom::Q;
using stabgeom::test::edited;
using stabgeom::test::refusal_of;

namespace {

// Kuznetsov-Nikolaev's inequalities for n = 3, 4 with the frequency scale declared.
const std::string kScaled = R"toml(id = "t.kn"
statement = "s"
[parameters]
n = { range = [3, 4], integer = true }
a = { range = ["1/64", 64], indices = [0, "n - 1"] }
x = [0, 100]
[polynomials]
P = "s^n + sum(a[k]*s^k, k, 0, n - 1)"
U = "sum(coeff(P, 2*k)*(-s)^k, k, 0, floor(n/2))"
[scaling]
weights = { "a[k]" = "n - k", x = 2 }
fix = "a[n - 1]"
[claim]
hypotheses = ["stable(P)", "x >= 0"]
conclusion = ["all(coeff(P, k)*coeff(P, k + 3) < coeff(P, k + 1)*coeff(P, k + 2), k, 0, n - 3)", "U(0) > 0", "real_simple_roots(U)", "U(x) != 0 or x > 0"]
)toml";

proofs::ProveOptions z3_only() {
  proofs::ProveOptions o;
  o.timeout = 20, o.rlimit = 2000000, o.budget = 50, o.backend = proofs::Backend::z3;
  return o;
}

}  // namespace

TEST_CASE("a declared scaling is checked at every instance and carried by the parts", "[proofs][scaling]") {
  const proofs::FileClaim f = proofs::load_claim_text(kScaled, "t.toml");
  REQUIRE(f.instances.size() == 2);
  for (const auto& inst : f.instances) {
    const proofs::FileClaim::Part& part = inst.parts.front();
    REQUIRE(part.statement.scaling);
    const proofs::Scaling& s = *part.statement.scaling;
    const auto& ps = part.claim.parameters;
    const long n = inst.families.front().second;
    REQUIRE(s.weights.size() == ps.size());
    for (std::size_t i = 0; i < ps.size(); ++i) {
      INFO(ps[i].name);
      if (ps[i].name == "x") CHECK(s.weights[i] == 2);
      else if (ps[i].name == "n") CHECK(s.weights[i] == 0);
      else CHECK(s.weights[i] == Q(n - std::stol(ps[i].name.substr(2))));
    }
    CHECK(ps[s.fixed].name == "a[" + std::to_string(n - 1) + "]");
    CHECK(s.declared == "s -> lambda s: a[k] -> lambda^(n - k) a[k], x -> lambda^2 x; a[n - 1] = 1");
    // The solver input is the normalised form: the fixed parameter is 1, the others have no
    // upper bound and an open (a) or closed (x) lower one.
    std::string why;
    const std::string smt2 = solve::smt2_input(part, solve::Encoding::lienard_chipart, why);
    REQUIRE(!smt2.empty());
    const std::string fixed = "|a[" + std::to_string(n - 1) + "]|";
    CHECK(smt2.find("(declare-fun " + fixed) == std::string::npos);
    CHECK(smt2.find("(> |a[0]| 0.0)") != std::string::npos);
    CHECK(smt2.find("(>= x 0.0)") != std::string::npos);
    CHECK(smt2.find("64.0") == std::string::npos);
    CHECK(smt2.find("100.0") == std::string::npos);
  }
}

TEST_CASE("an invariant claim keeps its truths along every orbit (the check against the exact evaluator)", "[proofs][scaling]") {
  // If the structural check let a claim through that the scale changes, the exact evaluator
  // would see a point and its image disagree. Integer weights and rational lambda keep
  // the image exact.
  const proofs::FileClaim f = proofs::load_claim_text(kScaled, "t.toml");
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<int> num(1, 40), lam(1, 6);
  int compared = 0, held = 0;
  for (const auto& inst : f.instances) {
    const proofs::FileClaim::Part& part = inst.parts.front();
    const proofs::Scaling& s = *part.statement.scaling;
    for (int trial = 0; trial < 60; ++trial) {
      proofs::Point p, image;
      Q lambda(lam(rng), lam(rng));
      lambda.canonicalize();
      for (std::size_t i = 0; i < part.claim.parameters.size(); ++i) {
        const auto& par = part.claim.parameters[i];
        Q v = par.lo == par.hi ? par.lo : Q(num(rng), 8);
        v.canonicalize();
        Q scale = 1;
        for (long k = 0; k < s.weights[i].get_num().get_si(); ++k) scale *= lambda;
        p.values.push_back(v);
        image.values.push_back(v * scale);
      }
      const proofs::Evaluation a = part.claim.evaluate(p), b = part.claim.evaluate(image);
      INFO(inst.label << " lambda " << lambda.get_str());
      CHECK(a.hypothesis == b.hypothesis);
      CHECK(a.conclusion == b.conclusion);
      ++compared;
      held += a.hypothesis == stabgeom::Truth::yes;
    }
  }
  CHECK(compared == 120);
  CHECK(held >= 10);  // the comparison met the hypothesis, not only its failures
}

TEST_CASE("the provers decide the normalised form, and the verdict says it holds beyond the box", "[proofs][scaling]") {
  const proofs::FileClaim f = proofs::load_claim_text(kScaled, "t.toml");
  const auto v = proofs::prove_part(f.instances.front().parts.front(), z3_only());
  CHECK(v.verdict == proofs::Outcome::confirmed);
  CHECK(v.strength == proofs::Strength::proved);
  INFO(v.reason);
  CHECK(v.reason.find("proved it: no point of the scale-normalised form (s -> lambda s: a[k] -> lambda^(n - k) a[k], "
                      "x -> lambda^2 x; a[n - 1] = 1, its invariance checked exactly when loaded), every x >= 0, a[0] > 0, "
                      "a[1] > 0 with a[2] = 1, satisfies the hypotheses and violates the conclusion, so none on those "
                      "points' orbits does (the box among them)") != std::string::npos);
  CHECK(v.normalised ==
        "s -> lambda s: a[k] -> lambda^(n - k) a[k], x -> lambda^2 x; a[n - 1] = 1; every x >= 0, a[0] > 0, a[1] > 0 with a[2] = 1");
  // A file of parts carries it per part, in the JSON too.
  const proofs::Claim* worst = nullptr;
  const auto all = proofs::prove_file_claim(f, z3_only(), worst);
  REQUIRE(all.parts.size() == 2);
  CHECK(all.parts[1].normalised == "s -> lambda s: a[k] -> lambda^(n - k) a[k], x -> lambda^2 x; a[n - 1] = 1; every x >= 0, "
                                   "a[0] > 0, a[1] > 0, a[2] > 0 with a[3] = 1");
  const auto j = proofs::to_json(*worst, all);
  REQUIRE(j["parts"].size() == 2);
  CHECK(j["parts"][1]["normalised"] == all.parts[1].normalised);
  CHECK(proofs::verdict_from_json(*worst, j, &f).parts[1].normalised == all.parts[1].normalised);  // and back
}

TEST_CASE("a counterexample of the normalised form off the box refutes nothing", "[proofs][scaling]") {
  // a0 < 64 a1^2 holds in the box (a0 <= 64 < 64 a1^2 for a1 >= 2) and is invariant (both
  // sides of degree 2), but false on the orbits: a1 = 1, a0 = 100. z3 finds that point; it
  // is no point of the claim, so the sampling verdict stands.
  const std::string text = R"toml(id = "t.off-box"
statement = "s"
[parameters]
a0 = ["1/64", 64]
a1 = [2, 64]
[polynomials]
P = "s^2 + a1*s + a0"
[scaling]
weights = { a0 = 2, a1 = 1 }
fix = "a1"
[claim]
hypotheses = "stable(P)"
conclusion = "a0 < 64*a1^2"
)toml";
  const proofs::FileClaim f = proofs::load_claim_text(text, "t.toml");
  const auto& part = f.instances.front().parts.front();
  const solve::Attempt a = solve::prove_part(part, solve::Encoding::lienard_chipart, 20, 2000000);
  CHECK(a.answer == solve::Answer::unknown);
  CHECK(a.note.find("off the box") != std::string::npos);
  const auto v = proofs::prove_part(part, z3_only());
  CHECK(v.verdict == proofs::Outcome::confirmed);
  CHECK(v.strength != proofs::Strength::proved);
}

TEST_CASE("a scaling the claim does not have is refused, naming the place and the reason", "[proofs][scaling]") {
  // Weights under which P's coefficients are no longer D - k u.
  CHECK(refusal_of(edited(kScaled, "\"n - k\"", "\"n - k + 1\"")) ==
        "t.toml:10:1: the claim is not invariant under the declared scaling (at n = 3): its coefficients' degrees are not D - "
        "k u for one u (that of s^3 is 0): its roots do not all scale alike (read \"P\"; expected weights under which every "
        "hypothesis and the conclusion keep their truth (docs/claim-language.md, [scaling])) [bad-claim-file]");
  // x scaled as the roots are not: U(x) mixes degrees.
  CHECK(refusal_of(edited(kScaled, "x = 2", "x = 1")).find("the argument does not scale as the polynomial's roots do") !=
        std::string::npos);
  // A comparison with a constant changes with the scale.
  CHECK(refusal_of(edited(kScaled, "\"x >= 0\"", "\"x >= 1\"")).find("x has degree 2 and 1 degree 0") != std::string::npos);
  // The fixed parameter: nonzero weight, positive range, a parameter at all.
  CHECK(refusal_of(edited(kScaled, "fix = \"a[n - 1]\"", "fix = \"x\"")) ==
        "t.toml:12:8: a range that is not positive (at n = 3): the scale that takes a point's value to 1 needs it > 0 (read "
        "\"x\"; expected a parameter whose range has lo > 0) [bad-claim-file]");
  CHECK(refusal_of(edited(kScaled, "fix = \"a[n - 1]\"", "fix = \"n\"")).find("not a parameter") != std::string::npos);
  CHECK(refusal_of(edited(kScaled, "fix = \"a[n - 1]\"", "fix = \"a[n]\"")).find("an index outside the parameter's indices") !=
        std::string::npos);
  CHECK(refusal_of(edited(kScaled, "weights = { \"a[k]\" = \"n - k\", x = 2 }", "weights = { x = 2 }"))
            .find("a parameter of weight 0 (at n = 3): no scale takes it to 1") != std::string::npos);
  // Malformed declarations.
  CHECK(refusal_of(edited(kScaled, "\"a[k]\" = ", "a = ")).find("an indexed parameter without its index variable") !=
        std::string::npos);
  CHECK(refusal_of(edited(kScaled, "x = 2", "\"x[k]\" = 2")).find("an index on a scalar parameter") != std::string::npos);
  CHECK(refusal_of(edited(kScaled, "x = 2", "y = 2")).find("not a real parameter of the file") != std::string::npos);
  CHECK(refusal_of(edited(kScaled, "x = 2", "n = 2")).find("not a real parameter of the file") != std::string::npos);
  CHECK(refusal_of(edited(kScaled, "\"n - k\"", "\"a[0]\"")).find("a weight that is not an integer expression") !=
        std::string::npos);
  CHECK(refusal_of(edited(kScaled, "fix = ", "lambda = 2\nfix = ")).find("unknown key") != std::string::npos);
  // Weights and indices that are no integers at some instance: named, with the place.
  CHECK(refusal_of(edited(kScaled, "\"n - k\"", "\"k/2\"")) ==
        "t.toml:11:23: a weight that is no integer (at n = 3) and k = 1 (read \"k/2\"; expected an integer weight at every "
        "instance and index) [bad-claim-file]");
  CHECK(refusal_of(edited(kScaled, "fix = \"a[n - 1]\"", "fix = \"a[n/2]\"")) ==
        "t.toml:12:8: an index that is no integer (at n = 3) (read \"a[n/2]\"; expected an integer index at every instance) "
        "[bad-claim-file]");
  // Region predicates are not checked, so they cannot be scaled.
  const std::string region = edited(edited(kScaled, "[scaling]", "[plane]\naxes = [0, 1]\n[scaling]"), "\"stable(P)\"",
                                      "\"not region_empty(P)\"");
  CHECK(refusal_of(region).find("region and curve predicates are not checked for invariance") != std::string::npos);
}
