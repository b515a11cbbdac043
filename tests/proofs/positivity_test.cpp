// The positivity certificate (proofs/positivity.hpp): which conclusions it proves, that it
// never proves one the exact evaluator finds false, and how judge_file_parts carries it.
#include <catch2/catch.hpp>

#include <random>
#include <string>

#include "geom/error.hpp"
#include "proofs/claim_file.hpp"
#include "proofs/positivity.hpp"
#include "proofs/prove.hpp"
#include "proofs/verdict_json.hpp"
#include "tests/support/claim_text.hpp"

namespace proofs = stabgeom::proofs;
using stabgeom::Q;
using stabgeom::test::edited;

namespace {

// Kuznetsov-Nikolaev's inequalities over the factor parameters, as the catalogue states them.
const std::string kFactored = R"toml(id = "t.factored"
statement = "s"
[parameters]
n = { range = [3, 7], integer = true }
r = ["1/16", 16]
b = { range = ["1/16", 16], indices = [1, "floor(n/2)"] }
c = { range = ["1/16", 16], indices = [1, "floor(n/2)"] }
[polynomials]
P = "(s + r)^(n - 2*floor(n/2)) * prod(s^2 + b[j]*s + c[j], j, 1, floor(n/2))"
[claim]
hypotheses = "stable(P)"
conclusion = "all(coeff(P, k)*coeff(P, k + 3) < coeff(P, k + 1)*coeff(P, k + 2), k, 0, n - 3)"
)toml";

// A claim over x, y with the given ranges and conclusion, and no hypothesis.
std::string over_xy(const std::string& x, const std::string& y, const std::string& conclusion) {
  return "id = \"t.xy\"\nstatement = \"s\"\n[parameters]\nx = " + x + "\ny = " + y + "\n[claim]\nconclusion = \"" +
         conclusion + "\"\n";
}

std::optional<proofs::PositivityCertificate> certificate_of(const std::string& text, std::string* why = nullptr) {
  const proofs::FileClaim f = proofs::load_claim_text(text, "t.toml");
  REQUIRE(f.instances.size() == 1);
  REQUIRE(f.instances.front().parts.size() == 1);
  return proofs::positivity_certificate(f.instances.front().parts.front(), why);
}

// A random rational in [lo, hi], the ends among the draws.
Q draw(std::mt19937_64& rng, const Q& lo, const Q& hi) {
  std::uniform_int_distribution<int> u(0, 64);
  const int k = u(rng);
  return lo + (hi - lo) * Q(k, 64);
}

// A QEPCAD B that says "a counterexample exists" of whatever it is asked: a broken back-end.
class ExistsLiar final : public proofs::Prover {
 public:
  std::string backend() const override { return "qepcad (lying)"; }
  std::string_view kind() const override { return "qepcad"; }
  proofs::solve::Encoding encoding() const override { return proofs::solve::Encoding::lienard_chipart; }
  proofs::solve::Attempt answer(const proofs::FileClaim::Part&, const proofs::Budget&) const override {
    proofs::solve::Attempt a;
    a.answer = proofs::solve::Answer::exists;
    a.qepcad = "(the liar's input)";
    return a;
  }
};

}  // namespace

TEST_CASE("Kuznetsov-Nikolaev over the factors has a positivity certificate at every n", "[proofs][positivity]") {
  const proofs::FileClaim f = proofs::load_claim_text(kFactored, "t.toml");
  REQUIRE(f.instances.size() == 5);
  std::mt19937_64 rng(11);
  for (const auto& inst : f.instances) {
    const long n = inst.families.front().second;
    REQUIRE(inst.parts.size() == 1);
    const proofs::FileClaim::Part& part = inst.parts.front();
    std::string why;
    const auto c = proofs::positivity_certificate(part, &why);
    INFO("n = " << n << ": " << why);
    REQUIRE(c);
    CHECK(c->gaps == static_cast<std::size_t>(n - 2));
    CHECK(c->terms >= 3);
    CHECK_THAT(c->text, Catch::StartsWith(n == 3 ? std::string("R - L of its comparison L < R")
                                                  : "R - L of each of its " + std::to_string(n - 2) + " comparisons L < R"));
    // What it proves, the exact evaluator finds at every point of the box it is asked about.
    for (int trial = 0; trial < 40; ++trial) {
      proofs::Point p;
      for (const auto& q : part.claim.parameters) p.values.push_back(draw(rng, q.lo, q.hi));
      const proofs::Evaluation e = part.claim.evaluate(p);
      INFO(e.detail);
      CHECK(e.conclusion == proofs::Truth::yes);
    }
  }
}

TEST_CASE("the certificate proves only what its terms' signs show", "[proofs][positivity]") {
  std::string why;
  // Positive coefficients in positive variables; even powers of a variable of either sign.
  CHECK(certificate_of(over_xy("[\"1/2\", 2]", "[\"1/2\", 2]", "x*y + x^2 > 0")));
  CHECK(certificate_of(over_xy("[-1, 1]", "[\"1/2\", 1]", "x^2 + y > 0")));
  CHECK(certificate_of(over_xy("[0, 1]", "[0, 1]", "x + y >= 0")));
  CHECK(certificate_of(over_xy("[0, 1]", "[0, 1]", "x + y + 1 > 0 and x*y < x*y + 1")));
  CHECK(certificate_of(over_xy("[0, 1]", "[\"1/2\", 1]", "1/(x + 1) > 0")));
  CHECK(certificate_of(over_xy("[0, 1]", "[\"1/2\", 1]", "-y < x")));  // x + y > 0: y > 0 alone suffices
  // Not shown (each is false somewhere in the box, or needs more than the signs).
  CHECK_FALSE(certificate_of(over_xy("[0, 1]", "[0, 1]", "x + y > 0"), &why));  // 0 at the origin
  CHECK_THAT(why, Catch::Contains("the gap of x + y > 0") && Catch::Contains("may be negative or zero"));
  CHECK_FALSE(certificate_of(over_xy("[-1, 1]", "[\"1/2\", 1]", "x^3 + y > 0")));  // odd power of x < 0
  CHECK_FALSE(certificate_of(over_xy("[\"1/2\", 2]", "[\"1/2\", 2]", "x*y - x > 0")));
  CHECK_FALSE(certificate_of(over_xy("[\"1/2\", 2]", "[\"1/2\", 2]", "x^2 - 2*x + 1 >= 0"), &why));  // true, but not by the signs
  CHECK_FALSE(certificate_of(over_xy("[0, 1]", "[\"1/2\", 1]", "x/(x - 2) < 1")));  // true, but not by the signs
  CHECK_FALSE(certificate_of(over_xy("[\"1/4\", 1]", "[\"1/2\", 1]", "x*y - x/4 > 0")));  // true, but not by the signs
  CHECK_FALSE(certificate_of(over_xy("[0, 1]", "[\"1/2\", 1]", "x*y - x/4 > 0")));  // 0 at x = 0
  CHECK_FALSE(certificate_of(over_xy("[\"1/4\", 1]", "[\"1/2\", 1]", "x*y - x/2 > 0")));  // 0 at y = 1/2
  CHECK_FALSE(certificate_of(over_xy("[0, 1]", "[\"1/2\", 1]", "x + y == y + x"), &why));
  CHECK_THAT(why, Catch::Contains("an equation"));
  CHECK_FALSE(certificate_of(over_xy("[0, 1]", "[\"1/2\", 1]", "x > 0 or y > 0"), &why));
  CHECK_THAT(why, Catch::Contains("not a conjunction of comparisons"));
  // Over the coefficients, Kuznetsov-Nikolaev needs its hypothesis: no certificate.
  const std::string coefficients = R"toml(id = "t.coefficients"
statement = "s"
[parameters]
a = { range = ["1/64", 64], indices = [0, 3] }
[polynomials]
P = "s^4 + sum(a[k]*s^k, k, 0, 3)"
[claim]
hypotheses = "stable(P)"
conclusion = "all(coeff(P, k)*coeff(P, k + 3) < coeff(P, k + 1)*coeff(P, k + 2), k, 0, 1)"
)toml";
  CHECK_FALSE(certificate_of(coefficients, &why));
  CHECK_THAT(why, Catch::Contains("may be negative"));
  // Named polynomials evaluated at a term, and composed: Q(-x) = y, Q(s + 1) = s^2 + (2 + x) s + 1 + x + y.
  const std::string named = "id = \"t.named\"\nstatement = \"s\"\n[parameters]\nx = [\"1/4\", 4]\ny = [\"1/4\", 4]\n"
                            "[polynomials]\nQ = \"s^2 + x*s + y\"\nR = \"Q(s + 1)\"\n[claim]\nconclusion = \"CONCLUSION\"\n";
  CHECK(certificate_of(edited(named, "CONCLUSION", "Q(x) > 0 and Q(-x) > 0 and coeff(R, 0) > 1 and coeff(R, 1) > 2")));
  CHECK_FALSE(certificate_of(edited(named, "CONCLUSION", "Q(-x) > y")));         // 0 > 0
  CHECK_FALSE(certificate_of(edited(named, "CONCLUSION", "coeff(R, 1) > 3")));  // false at x = 1/4
  // The expansion is bounded (a million products of terms): positive, but not expanded.
  CHECK(certificate_of(over_xy("[\"1/2\", 1]", "[\"1/2\", 1]", "sum((x + y + 1)^30, k, 1, 10) > 0")));
  CHECK_FALSE(certificate_of(over_xy("[\"1/2\", 1]", "[\"1/2\", 1]", "sum((x + y + 1)^30, k, 1, 100) > 0"), &why));
  CHECK_THAT(why, Catch::Contains("the expansion takes more than 1000000 products of terms"));
  // A predicate the expansion does not know.
  CHECK_FALSE(certificate_of(edited(coefficients, "conclusion = \"all(", "conclusion = \"stable(P) and all("), &why));
  CHECK_THAT(why, Catch::Contains("stable(P)"));
}

TEST_CASE("the certificate is never found where the exact evaluator finds the conclusion false", "[proofs][positivity]") {
  // Random quadratic forms in x, y (some coefficients negative) over boxes that may reach
  // below 0: wherever a certificate is found, every drawn point satisfies the conclusion.
  std::mt19937_64 rng(5);
  std::uniform_int_distribution<int> coefficient(-2, 5), end(-2, 3);
  const char* rels[] = {">", ">="};
  int certified = 0, refuted = 0;
  for (int trial = 0; trial < 300; ++trial) {
    std::string terms;
    for (const char* m : {"1", "x", "y", "x*y", "x^2", "y^3"}) terms += " + (" + std::to_string(coefficient(rng)) + ")*" + m;
    const int xl = end(rng), yl = end(rng);
    const std::string text = over_xy("[" + std::to_string(xl) + ", " + std::to_string(xl + 2) + "]",
                                     "[" + std::to_string(yl) + ", " + std::to_string(yl + 2) + "]",
                                     "0" + terms + " " + rels[trial % 2] + " 0");
    const proofs::FileClaim f = proofs::load_claim_text(text, "t.toml");
    const proofs::FileClaim::Part& part = f.instances.front().parts.front();
    const bool found = proofs::positivity_certificate(part).has_value();
    certified += found;
    bool held = true;
    for (int k = 0; k < 30; ++k) {
      proofs::Point p;
      for (const auto& q : part.claim.parameters) p.values.push_back(draw(rng, q.lo, q.hi));
      held = held && part.claim.evaluate(p).conclusion == proofs::Truth::yes;
    }
    INFO(text);
    if (found) CHECK(held);
    refuted += !held;
  }
  CHECK(certified >= 20);
  CHECK(refuted >= 20);
}

TEST_CASE("a part with a certificate is proved by it, in every run, and a counterexample to it is a bug", "[proofs][positivity]") {
  const proofs::FileClaim f = proofs::load_claim_text(kFactored, "t.toml");
  auto sampled = [](const proofs::FileClaim::Part&) {
    proofs::Verdict v;
    v.verdict = proofs::Outcome::confirmed, v.strength = proofs::Strength::exact_instances, v.reason = "sampled";
    v.normalised = "a form";
    return v;
  };
  const proofs::Claim* worst = nullptr;
  const proofs::Verdict v = proofs::judge_file_parts(f, sampled, worst);
  CHECK(v.strength == proofs::Strength::proved);
  REQUIRE(v.parts.size() == 5);
  for (const auto& p : v.parts) {
    CHECK(p.strength == proofs::Strength::proved);
    CHECK(p.backend == proofs::kPositivityCertificate);
    CHECK(p.encoding == "expansion");
    CHECK(p.normalised.empty());
    CHECK_THAT(p.reason, Catch::StartsWith("proved by the positivity certificate, which needs no solver: ") &&
                             Catch::EndsWith("besides, the sampling and the provers: sampled"));
    CHECK_THAT(p.positivity, Catch::Contains("expanded exactly over Q"));
  }
  // The field survives the JSON codec, on the claim and on each part.
  const proofs::Verdict back = proofs::verdict_from_json(*worst, proofs::to_json(*worst, v), &f);
  CHECK(back.positivity == v.positivity);
  REQUIRE(back.parts.size() == v.parts.size());
  CHECK(back.parts[2].positivity == v.parts[2].positivity);

  // A proof by a solver keeps its back-end, and the certificate agrees.
  auto solver = [](const proofs::FileClaim::Part&) {
    proofs::Verdict w;
    w.verdict = proofs::Outcome::confirmed, w.strength = proofs::Strength::proved, w.backend = "z3 test", w.reason = "proved";
    return w;
  };
  const proofs::Verdict s = proofs::judge_file_parts(f, solver, worst);
  CHECK(s.parts[0].backend == "z3 test");
  CHECK(s.parts[0].agreed == std::vector<std::string>{proofs::kPositivityCertificate});
  CHECK_THAT(s.parts[0].reason, Catch::StartsWith("proved; agreed: the positivity certificate ("));

  auto contradict = [](const proofs::FileClaim::Part&) {
    proofs::Verdict r;
    r.verdict = proofs::Outcome::refuted;
    return r;
  };
  CHECK_THROWS_AS(proofs::judge_file_parts(f, contradict, worst), stabgeom::InternalError);

  // QEPCAD B's "a counterexample exists" beside a certificate: a disagreement, with its input.
  const proofs::FileClaim::Part& part = f.instances[2].parts.front();  // n = 5
  proofs::ProveOptions o;
  o.budget = 20;
  o.strategy = proofs::Strategy::ask(std::make_shared<ExistsLiar>());
  const std::vector<proofs::Step> plan = proofs::steps(*o.strategy, proofs::budget_of(o));
  const std::vector<proofs::Answered> answers{proofs::ask(part, plan.front())};
  try {
    proofs::conclude(part, o, answers);
    FAIL("a counterexample that exists beside a certificate is no verdict");
  } catch (const proofs::Disagreement& d) {
    CHECK_THAT(std::string(d.what()), Catch::Contains("but its conclusion has a positivity certificate"));
    REQUIRE(d.inputs.size() == 1);
    CHECK(d.inputs[0].text == "(the liar's input)");
  }
}
