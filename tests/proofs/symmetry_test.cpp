// [symmetry]: the exact check of a declared map (at every instance), the parts it splits the
// conclusion into, the proofs it carries from one conjunct to another, and the declarations
// that must be refused.
#include <catch2/catch.hpp>

#include <random>
#include <string>

#include "geom/error.hpp"
#include "proofs/claim_file.hpp"
#include "proofs/verdict_json.hpp"
#include "reports/text.hpp"
#include "tests/support/claim_text.hpp"

namespace proofs = stabgeom::proofs;
using stabgeom::Q;
using stabgeom::test::edited;
using stabgeom::test::refusal_of;
using stabgeom::test::without_scaling;

namespace {

// Kuznetsov-Nikolaev's inequalities with the reversal P -> s^n P(1/s) / P(0) declared.
const std::string kReversed = R"toml(id = "t.reversal"
statement = "s"
[parameters]
n = { range = [3, 6], integer = true }
a = { range = ["1/64", 64], indices = [0, "n - 1"] }
[polynomials]
P = "s^n + sum(a[k]*s^k, k, 0, n - 1)"
[scaling]
weights = { "a[k]" = "n - k" }
fix = "a[n - 1]"
[symmetry]
map = { "a[k]" = "coeff(P, n - k) / coeff(P, 0)" }
[claim]
hypotheses = "stable(P)"
conclusion = "all(coeff(P, k)*coeff(P, k + 3) < coeff(P, k + 1)*coeff(P, k + 2), k, 0, n - 3)"
)toml";

// The reversal of a point of P's coefficients, by hand: a'[k] = a[n-k] / a[0] (a[n] = 1).
std::vector<Q> reversed(const std::vector<Q>& point, long n) {
  std::vector<Q> out = point;  // point[0] is n, point[1 + k] is a[k]
  for (long k = 0; k < n; ++k) out[1 + k] = (n - k == n ? Q(1) : point[1 + n - k]) / point[1];
  return out;
}

proofs::Verdict proved_verdict(const std::string& why) {
  proofs::Verdict v;
  v.verdict = proofs::Outcome::confirmed, v.strength = proofs::Strength::proved, v.reason = why, v.backend = "z3 test";
  v.encoding = "lienard-chipart";
  return v;
}
proofs::Verdict open_verdict() {
  proofs::Verdict v;
  v.verdict = proofs::Outcome::confirmed, v.strength = proofs::Strength::exact_instances, v.reason = "sampled";
  return v;
}

}  // namespace

TEST_CASE("a declared symmetry splits the conclusion into conjuncts and links each to its image", "[proofs][symmetry]") {
  const proofs::FileClaim f = proofs::load_claim_text(kReversed, "t.toml");
  REQUIRE(f.instances.size() == 4);
  for (const auto& inst : f.instances) {
    const long n = inst.families.front().second;
    REQUIRE(inst.parts.size() == static_cast<std::size_t>(n - 2));
    for (std::size_t j = 0; j < inst.parts.size(); ++j) {
      const proofs::FileClaim::Part& part = inst.parts[j];
      CHECK(part.label == "n = " + std::to_string(n) + ", k = " + std::to_string(j));
      REQUIRE(part.statement.symmetry);
      CHECK(part.statement.conjunct == j);
      REQUIRE(part.statement.scaling);
      const proofs::Symmetry& s = *part.statement.symmetry;
      REQUIRE(s.image.size() == inst.parts.size());
      // Conjunct k at the reversed point is conjunct n - 3 - k, times 1/a[0]^2.
      CHECK(s.image[j] == static_cast<std::size_t>(n - 3) - j);
      CHECK(s.factor[j] == "1/a[0]^2");
      CHECK(s.declared == "a[k] -> coeff(P, n - k)/coeff(P, 0)");
    }
  }
}

TEST_CASE("the checked symmetry agrees with the exact evaluator at random points and their images", "[proofs][symmetry]") {
  const proofs::FileClaim f = proofs::load_claim_text(kReversed, "t.toml");
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<int> num(1, 400), den(1, 60);
  int held = 0;
  for (const auto& inst : f.instances) {
    const long n = inst.families.front().second;
    for (int trial = 0; trial < 60; ++trial) {
      // Stable points come from products of (s + r): positive roots' reversal is exact too.
      std::vector<Q> poly = {Q(1)};
      for (long i = 0; i < n; ++i) {
        const Q r(num(rng), den(rng));
        std::vector<Q> next(poly.size() + 1, Q(0));
        for (std::size_t k = 0; k < poly.size(); ++k) next[k] += r * poly[k], next[k + 1] += poly[k];
        poly = next;
      }
      proofs::Point x;
      x.values.push_back(Q(n));
      for (long k = 0; k < n; ++k) x.values.push_back(trial % 2 ? poly[static_cast<std::size_t>(k)] : Q(num(rng), den(rng)));
      proofs::Point sx;
      sx.values = reversed(x.values, n);
      for (std::size_t j = 0; j < inst.parts.size(); ++j) {
        const proofs::FileClaim::Part& part = inst.parts[j];
        const proofs::FileClaim::Part& image = inst.parts[part.statement.symmetry->image[j]];
        const proofs::Evaluation at_x = part.claim.evaluate(x), at_sx = image.claim.evaluate(sx);
        INFO(at_x.detail << " | " << at_sx.detail);
        CHECK(at_x.hypothesis == at_sx.hypothesis);
        if (at_x.hypothesis == proofs::Truth::yes) {
          ++held;
          CHECK(at_x.conclusion == at_sx.conclusion);
        }
      }
    }
  }
  CHECK(held >= 100);
}

TEST_CASE("a conjunct left open is proved from its image's proof, and a counterexample to it is a bug", "[proofs][symmetry]") {
  // Each side times a parameter w > 0 that is no coefficient of P: the inequalities stay true
  // and symmetric, and no certificate proves them (the Hermite certificate proves the plain
  // ones over stable(P)'s root gaps), so every part is the judge's to decide.
  const std::string weighted = edited(edited(kReversed, "a = { range", "w = [1, 2]\na = { range"),
                                      "coeff(P, k)*coeff(P, k + 3) < coeff(P, k + 1)*coeff(P, k + 2)",
                                      "w*coeff(P, k)*coeff(P, k + 3) < w*coeff(P, k + 1)*coeff(P, k + 2)");
  const proofs::FileClaim f = proofs::load_claim_text(weighted, "t.toml");
  // A judge that proves only the conjuncts k >= n - 3 - k (as the provers do at n = 7, 8).
  auto judge = [](const proofs::FileClaim::Part& p) {
    const std::size_t j = p.statement.conjunct, mirror = p.statement.symmetry->image[j];
    return j >= mirror ? proved_verdict("proved " + p.label) : open_verdict();
  };
  const proofs::Claim* worst = nullptr;
  const proofs::Verdict v = proofs::judge_file_parts(f, judge, worst);
  CHECK(v.verdict == proofs::Outcome::confirmed);
  CHECK(v.strength == proofs::Strength::proved);
  REQUIRE(v.parts.size() == 1 + 2 + 3 + 4);
  const proofs::PartVerdict& p = v.parts[3];  // n = 5, k = 0, from k = 2
  CHECK(p.label == "n = 5, k = 0");
  CHECK(p.by_symmetry == "n = 5, k = 2");
  CHECK(p.strength == proofs::Strength::proved);
  CHECK(p.backend == "z3 test");
  CHECK(p.reason.find("n = 5, k = 0 at x is n = 5, k = 2 at sigma(x) times 1/a[0]^2 > 0") != std::string::npos);
  CHECK(p.reason.find("proved n = 5, k = 2") != std::string::npos);
  CHECK(v.parts[5].by_symmetry.empty());  // n = 5, k = 2: proved itself
  // The terminal's part lines say where the proof came from.
  CHECK_THAT(stabgeom::reports::parts_text(v),
             Catch::Contains("  n = 5, k = 0: confirmed (proved) — from n = 5, k = 2's proof, by the declared symmetry\n") &&
                 Catch::Contains("  n = 5, k = 2: confirmed (proved)\n"));
  // The field survives the JSON codec.
  const proofs::Verdict back = proofs::verdict_from_json(*worst, proofs::to_json(*worst, v), &f);
  REQUIRE(back.parts.size() == v.parts.size());
  CHECK(back.parts[3].by_symmetry == "n = 5, k = 2");

  // Nothing is carried where the image is not proved either.
  auto none = [](const proofs::FileClaim::Part&) { return open_verdict(); };
  const proofs::Verdict w = proofs::judge_file_parts(f, none, worst);
  CHECK(w.strength == proofs::Strength::exact_instances);
  for (const auto& part : w.parts) CHECK(part.by_symmetry.empty());

  // A certified counterexample to a conjunct whose image is proved.
  auto contradict = [](const proofs::FileClaim::Part& q) {
    if (q.label == "n = 4, k = 0") {
      proofs::Verdict r;
      r.verdict = proofs::Outcome::refuted;
      return r;
    }
    return proved_verdict("proved");
  };
  CHECK_THROWS_AS(proofs::judge_file_parts(f, contradict, worst), stabgeom::InternalError);
}

TEST_CASE("a symmetry the claim does not have is refused, naming the place and the reason", "[proofs][symmetry]") {
  const std::string map = R"x("a[k]" = "coeff(P, n - k) / coeff(P, 0)")x";
  // Not the reversal: the polynomial at sigma(x) is not P's coefficients reversed, up to one factor.
  CHECK_THAT(refusal_of(edited(kReversed, "coeff(P, n - k) / coeff(P, 0)", "coeff(P, n - k)")),
             Catch::Contains("t.toml:11:1: the claim is not symmetric under the declared map (at n = 3)") &&
                 Catch::Contains("in order or reversed") && Catch::Contains("read \"stable(P)\""));
  CHECK_THAT(refusal_of(edited(kReversed, "coeff(P, n - k) / coeff(P, 0)", "a[k] + 1")),
             Catch::Contains("not symmetric"));
  // Without the scaling, the proof's domain is the box, which the reversal leaves.
  CHECK_THAT(refusal_of(without_scaling(kReversed)),
             Catch::Contains("the image of a[0] is not shown to stay in its domain [1/64, 64]"));
  // Conjuncts that the map does not permute (k = n - 3 has no image among k = 0 ... n - 4).
  CHECK_THAT(refusal_of(edited(edited(kReversed, "k, 0, n - 3)", "k, 0, n - 4)"), "range = [3, 6]", "range = [4, 6]")),
             Catch::Contains("(at n = 4)") && Catch::Contains("no conjunct at sigma(x) is a positive monomial times this one"));
  // A strictness that differs between a conjunct and its image.
  CHECK_THAT(refusal_of(edited(kReversed, "conclusion = \"all(coeff(P, k)*coeff(P, k + 3) < coeff(P, k + 1)*coeff(P, k + 2), k, 0, n - 3)\"",
                                     "conclusion = [\"coeff(P, 0)*coeff(P, 3) < coeff(P, 1)*coeff(P, 2)\", \"coeff(P, n - 3)*coeff(P, n) <= coeff(P, n - 2)*coeff(P, n - 1)\"]")),
             Catch::Contains("(at n = 4)") && Catch::Contains("no conjunct at sigma(x)"));
  // A conjunct that is no comparison, and one that divides by a parameter.
  CHECK_THAT(refusal_of(edited(kReversed, "conclusion = \"all(", "conclusion = \"stable(diff(P)) and all(")),
             Catch::Contains("a conjunct that is not one comparison of two scalars"));
  CHECK_THAT(refusal_of(edited(edited(kReversed, "coeff(P, k + 1)*coeff(P, k + 2), k", "coeff(P, k + 1)*coeff(P, k + 2)/a[0], k"), "coeff(P, k)*coeff(P, k + 3) <", "coeff(P, k)*coeff(P, k + 3)/a[0] <")),
             Catch::Contains("a division by a term that is not constant"));
  // Conclusions that are no conjunction, an iff, region predicates.
  CHECK_THAT(refusal_of(edited(kReversed, "conclusion = \"all(coeff(P, k)*coeff(P, k + 3) < coeff(P, k + 1)*coeff(P, k + 2), k, 0, n - 3)\"",
                                     "conclusion = \"coeff(P, 0) > 0 or coeff(P, 1) > 0\"")),
             Catch::Contains("t.toml:11:1: a symmetry permutes the conjuncts of the conclusion, and this conclusion is none"));
  CHECK_THAT(refusal_of(edited(kReversed, "hypotheses = \"stable(P)\"\nconclusion = \"",
                                     "conclusion = \"stable(P) iff ")),
             Catch::Contains("a symmetry permutes the conjuncts"));
  // The table's shape: keys, parameters, images.
  CHECK_THAT(refusal_of(edited(kReversed, "map = {", "maps = {")), Catch::Contains("maps"));
  CHECK_THAT(refusal_of(edited(kReversed, map, R"x("b[k]" = "a[k]")x")), Catch::Contains("not a real parameter of the file"));
  CHECK_THAT(refusal_of(edited(kReversed, map, R"x(n = "3")x")), Catch::Contains("not a real parameter of the file"));
  CHECK_THAT(refusal_of(edited(kReversed, map, R"x(a = "1")x")), Catch::Contains("an indexed parameter without its index variable"));
  CHECK_THAT(refusal_of(edited(kReversed, map, R"x("a[k]" = "stable(P)")x")), Catch::Contains("an image that is not a scalar expression"));
  CHECK_THAT(refusal_of(edited(kReversed, map, R"x("a[k]" = "coeff(P, n - k) / ")x")), Catch::Contains("t.toml:12:"));
  CHECK_THAT(refusal_of(edited(kReversed, "map = { " + map + " }", "map = {}")), Catch::Contains("not a table of images"));
}

TEST_CASE("a symmetry that swaps two parameters of one range needs no scaling", "[proofs][symmetry]") {
  const std::string text = R"toml(id = "t.swap"
statement = "s"
[parameters]
x = ["1/4", 4]
y = ["1/4", 4]
[symmetry]
map = { x = "y", y = "x" }
[claim]
hypotheses = "x*y > 0"
conclusion = ["x^2 + y > 0", "y^2 + x > 0", "x + y > 0"]
)toml";
  const proofs::FileClaim f = proofs::load_claim_text(text, "t.toml");
  REQUIRE(f.instances.front().parts.size() == 3);
  const proofs::Symmetry& s = *f.instances.front().parts.front().statement.symmetry;
  CHECK(s.image == std::vector<std::size_t>{1, 0, 2});
  CHECK(s.factor == std::vector<std::string>{"1", "1", "1"});
  CHECK(f.instances.front().parts[2].label == "conjunct 3");
  // A box of another range is not kept.
  CHECK_THAT(refusal_of(edited(text, "y = [\"1/4\", 4]", "y = [\"1/4\", 5]")),
             Catch::Contains("the image of x is not shown to stay in its domain [1/4, 4]"));
}
