// The decision procedure: theorems are proved (and confirmed by the other encoding),
// falsehoods refuted through models that the exact evaluator certifies, a timeout leaves
// the sampling verdict, a bad model is never a counterexample, QEPCAD B re-checks Z3's
// proofs, and a disagreement between the encodings or the back-ends is an internal error.
#include <catch2/catch.hpp>

#include <filesystem>
#include <set>
#include <stdexcept>

#include "geom/error.hpp"
#include "proofs/claim_file.hpp"
#include "proofs/formula.hpp"
#include "proofs/prove.hpp"
#include "tests/support/run.hpp"
#include "tests/support/scratch.hpp"

namespace proofs = stabgeom::proofs;
namespace solve = stabgeom::proofs::solve;

namespace {

proofs::FileClaim example(const std::string& name) {
  return proofs::load_claim_files({std::string(STABGEOM_EXAMPLES) + "/" + name}).front();
}

proofs::ProveOptions options(double timeout, long budget = 50, proofs::Backend backend = proofs::Backend::all) {
  proofs::ProveOptions o;
  o.timeout = timeout, o.budget = budget, o.backend = backend, o.seed = 1, o.threads = 1;
  return o;
}

proofs::Verdict proved(const proofs::FileClaim& f, double timeout = 20, proofs::Backend backend = proofs::Backend::z3) {
  const proofs::Claim* worst = nullptr;
  return proofs::prove_file_claim(f, options(timeout, 50, backend), worst);
}

bool has_prefix(const std::vector<std::string>& v, const std::string& prefix) {
  for (const auto& x : v)
    if (x.rfind(prefix, 0) == 0) return true;
  return false;
}

proofs::FileClaim text(const std::string& params, const std::string& polynomials, const std::string& claim) {
  return proofs::load_claim_text("id = \"t.p\"\nstatement = \"s\"\n[parameters]\n" + params + "[polynomials]\n" + polynomials +
                                     "[claim]\n" + claim,
                                 "t.toml");
}

// A false claim: refuted through a z3 model that the exact evaluator certifies, and that
// z3 re-checks as a ground formula.
void refuted_through_model(const proofs::FileClaim& f) {
  const proofs::Claim* worst = nullptr;
  const auto v = proofs::prove_file_claim(f, options(20, 50, proofs::Backend::z3), worst);
  REQUIRE(v.verdict == stabgeom::proofs::Outcome::refuted);
  REQUIRE(v.certificate);
  CHECK(worst->evaluate(v.certificate->point).violated());
  CHECK(v.method == proofs::Method::prove);
  CHECK(v.confirmation.rfind("re-checked by z3 as a ground formula", 0) == 0);
}

// A prover that answers the same whatever it is asked: a broken back-end, for the tests
// that show a disagreement is caught.
class Liar final : public proofs::Prover {
 public:
  Liar(solve::Answer answer, std::string_view kind) : answer_(answer), kind_(kind) {}
  std::string backend() const override { return std::string(kind_) + " (lying)"; }
  std::string_view kind() const override { return kind_; }
  solve::Encoding encoding() const override { return solve::Encoding::lienard_chipart; }
  solve::Attempt answer(const proofs::FileClaim::Part&, const proofs::Budget&) const override {
    solve::Attempt a;
    a.answer = answer_;
    (kind_ == "qepcad" ? a.qepcad : a.smt2) = "(the liar's input)";
    return a;
  }

 private:
  solve::Answer answer_;
  std::string_view kind_;
};

proofs::Strategy ask(std::shared_ptr<const proofs::Prover> p) { return proofs::Strategy::ask(std::move(p)); }

}  // namespace

TEST_CASE("theorems are proved, each part confirmed by the other encoding", "[proofs][prove]") {
  for (const char* name : {"routh_hurwitz_n3.toml", "routh_hurwitz_n4.toml", "midpoint_n2.toml", "sector_quadratic.toml",
                           "shifted_cubic.toml", "schur_quadratic.toml"}) {
    INFO(name);
    const auto v = proved(example(name));
    CHECK(v.verdict == stabgeom::proofs::Outcome::confirmed);
    CHECK(v.strength == stabgeom::proofs::Strength::proved);
    for (const auto& p : v.parts) {
      INFO(p.label);
      CHECK(p.strength == stabgeom::proofs::Strength::proved);
      CHECK(p.backend.rfind("z3 ", 0) == 0);
      CHECK(has_prefix(p.agreed, "z3 4"));  // the other encoding
    }
    if (v.parts.empty()) CHECK(v.confirmation.rfind("agreed: z3 ", 0) == 0);
  }
  // A product of stable polynomials (a quadratic and a linear factor) is stable, and back.
  const auto product = text("p = { range = [-4, 4], linear = true, indices = [0, 1] }\nr = { range = [-4, 4], linear = true }\n",
                            "P = \"s^2 + p[1]*s + p[0]\"\nR = \"s + r\"\n",
                            "conclusion = \"stable(P*R) iff (stable(P) and stable(R))\"\n");
  CHECK(proved(product).strength == stabgeom::proofs::Strength::proved);
  // Kharitonov for cubics: the box of monic cubics l_k <= a_k <= u_k is stable when its
  // four Kharitonov polynomials are (t_k in [0, 1] picks the point of the box).
  const auto kharitonov = text(
      "l = { range = [\"1/4\", 4], indices = [0, 2] }\nw = { range = [0, 4], linear = true, indices = [0, 2] }\n"
      "t = { range = [0, 1], linear = true, indices = [0, 2] }\n",
      "P = \"s^3 + sum((l[k] + t[k]*w[k])*s^k, k, 0, 2)\"\n"
      "K1 = \"s^3 + l[0] + l[1]*s + (l[2] + w[2])*s^2\"\nK2 = \"s^3 + (l[0] + w[0]) + (l[1] + w[1])*s + l[2]*s^2\"\n"
      "K3 = \"s^3 + l[0] + (l[1] + w[1])*s + (l[2] + w[2])*s^2\"\nK4 = \"s^3 + (l[0] + w[0]) + l[1]*s + l[2]*s^2\"\n",
      "hypotheses = [\"stable(K1)\", \"stable(K2)\", \"stable(K3)\", \"stable(K4)\"]\nconclusion = \"stable(P)\"\n");
  CHECK(proved(kharitonov).strength == stabgeom::proofs::Strength::proved);
}

TEST_CASE("falsehoods are refuted through models the exact evaluator certifies", "[proofs][prove]") {
  for (const char* name : {"midpoint_n3.toml", "routh_hurwitz_wrong.toml"}) {
    INFO(name);
    refuted_through_model(example(name));
  }
}

TEST_CASE("where the procedure gives up, the sampling verdict stands and says so", "[proofs][prove]") {
  // Gauss-Lucas at degree 8 (four quadratic factors) is far beyond nlsat in a millisecond.
  const auto f = example("gauss_lucas.toml");
  const auto& part = f.instances.back().parts.front();  // e = 1, m = 4: degree 9
  const auto v = proofs::prove_part(part, options(0.001, 20));
  CHECK(v.verdict == stabgeom::proofs::Outcome::confirmed);
  CHECK(v.strength == stabgeom::proofs::Strength::exact_instances);
  CHECK(v.reason.find("the decision procedures did not decide it: z3 4") != std::string::npos);
  CHECK(v.reason.find("(lienard-chipart): unknown after") != std::string::npos);
  CHECK(v.reason.find("qepcad B 1.74 (lienard-chipart): unknown after") != std::string::npos);
}

TEST_CASE("a model that fails the exact check is not a counterexample", "[proofs][prove]") {
  // x^2 != 2 fails only at x = sqrt 2, which z3 finds as an algebraic number; its rational
  // rounding satisfies the claim, so the exact check refuses it and sampling decides.
  const auto f = text("x = { range = [1, 2], linear = true }\n", "P = \"s + x\"\n", "conclusion = \"x^2 != 2\"\n");
  const auto& part = f.instances.front().parts.front();
  const auto a = solve::prove_part(part, solve::Encoding::lienard_chipart, 20);
  CHECK(a.answer == solve::Answer::bad_model);
  CHECK(a.note.find("is not violated by the exact evaluation") != std::string::npos);
  const auto v = proofs::prove_part(part, options(20, 50, proofs::Backend::z3));
  CHECK(v.verdict == stabgeom::proofs::Outcome::confirmed);
  CHECK(v.strength == stabgeom::proofs::Strength::exact_instances);
  CHECK_FALSE(v.certificate);
  CHECK(v.reason.find("bad-model") != std::string::npos);
}

TEST_CASE("the written SMT-LIB text is what z3 decided: the plain z3 binary gives the same answer", "[proofs][prove]") {
  // A proof and a refutation, each part in both encodings: the file a reader gets, run by
  // `z3 FILE`, answers what stabgeom's answer was (unsat, or sat for a certified model).
  const stabgeom::test::Scratch scratch("prove-smt2-rerun");
  int decided = 0;
  for (const auto& [name, expected] : {std::pair{"routh_hurwitz_n4.toml", solve::Answer::unsat},
                                       std::pair{"midpoint_n3.toml", solve::Answer::sat}}) {
    const auto f = example(name);
    for (const auto& part : f.instances.front().parts)
      for (const auto e : {solve::Encoding::lienard_chipart, solve::Encoding::routh}) {
        INFO(name << " " << part.label << " " << solve::to_string(e));
        const auto a = solve::prove_part(part, e, 20);
        if (a.answer != expected) continue;  // an encoding may give up (it never answers otherwise)
        ++decided;
        const std::string file = scratch / "part.smt2";
        stabgeom::test::spit(file, a.smt2);
        const auto r = stabgeom::test::run("/bin/sh", {"-c", "z3 -T:20 '" + file + "'"});
        CHECK(r.out.rfind(expected == solve::Answer::unsat ? "unsat\n" : "sat\n", 0) == 0);
      }
  }
  CHECK(decided >= 4);  // both parts of the theorem and the falsehood, in at least one encoding
}

TEST_CASE("a disagreement between the encodings is an internal error", "[proofs][prove]") {
  // One encoding broken so that it "proves" a false claim: the other finds a certified
  // counterexample, and the two answers together are an internal error.
  const auto f = example("midpoint_n3.toml");
  const auto& part = f.instances.front().parts.front();
  auto o = options(20, 50, proofs::Backend::z3);
  o.strategy = proofs::Strategy::race(
      {ask(std::make_shared<Liar>(solve::Answer::unsat, "z3")), ask(proofs::z3_prover(solve::Encoding::routh))});
  // The decision says so with both inputs, and writes nothing.
  const auto steps = proofs::steps(*o.strategy, proofs::budget_of(o));
  std::vector<proofs::Answered> answers;
  for (const auto& step : steps) answers.push_back(proofs::ask(part, step));
  try {
    proofs::conclude(part, o, answers);
    FAIL("a proof beside a certified model is no verdict");
  } catch (const proofs::Disagreement& d) {
    CHECK(std::string(d.what()).find("the decision procedures disagree") != std::string::npos);
    REQUIRE(d.inputs.size() == 2);
    CHECK(d.inputs[0].text == "(the liar's input)");
    CHECK(d.inputs[1].encoding == "routh");
  }
  // Deciding the part in this process saves both inputs and names the directory.
  std::string message;
  try {
    proofs::prove_part(part, o);
  } catch (const stabgeom::InternalError& e) {  // what main reports as an internal error (exit 70)
    message = e.what();
  }
  CHECK(message.find("the decision procedures disagree") != std::string::npos);
  const auto at = message.find("both inputs are in ");
  REQUIRE(at != std::string::npos);
  const std::filesystem::path saved = message.substr(at + 19);
  CHECK(std::filesystem::exists(saved / "z3.lienard-chipart.smt2"));
  CHECK(std::filesystem::exists(saved / "z3.routh.smt2"));
  std::filesystem::remove_all(saved);
  CHECK(proofs::prove_part(part, options(20, 50, proofs::Backend::z3)).verdict == stabgeom::proofs::Outcome::refuted);
}

TEST_CASE("a strategy is flattened into steps with their guards and time limits", "[proofs][prove]") {
  const auto lc = ask(proofs::z3_prover(solve::Encoding::lienard_chipart));
  const auto routh = ask(proofs::z3_prover(solve::Encoding::routh));
  const auto qe = ask(proofs::qepcad_prover());
  const auto steps = proofs::steps(
      proofs::Strategy::unless_sat(proofs::Strategy::race({lc, proofs::Strategy::try_for(routh, 5)}), qe), {20});
  REQUIRE(steps.size() == 3);
  CHECK(steps[0].budget.seconds == 20);
  CHECK(steps[1].budget.seconds == 5);
  CHECK(steps[1].prover->encoding() == solve::Encoding::routh);
  CHECK(steps[0].unless_sat_of.empty());
  CHECK(steps[2].unless_sat_of == std::vector<std::size_t>{0, 1});
  CHECK(steps[2].prover->kind() == "qepcad");
  // QEPCAD B is asked unless a z3 step holds a certified model.
  std::vector<std::optional<proofs::Answered>> said(3);
  CHECK(proofs::asked(steps[2], said));
  said[1] = proofs::Answered{"z3", {}};
  said[1]->attempt.answer = solve::Answer::unknown;
  CHECK(proofs::asked(steps[2], said));
  said[1]->attempt.answer = solve::Answer::sat;
  CHECK_FALSE(proofs::asked(steps[2], said));
  // The default portfolio is that shape, and --backend picks from it.
  CHECK(proofs::steps(proofs::portfolio(proofs::Backend::all), {20}).size() == 3);
  CHECK(proofs::steps(proofs::portfolio(proofs::Backend::z3), {20}).size() == 2);
  CHECK(proofs::steps(proofs::portfolio(proofs::Backend::qepcad), {20}).front().prover->kind() == "qepcad");
}

TEST_CASE("QEPCAD B re-checks Z3's proofs and decides alone", "[proofs][prove][qepcad]") {
  REQUIRE(solve::qepcad_version().rfind("qepcad B ", 0) == 0);  // tools/install-deps.sh installs it
  for (const char* name : {"routh_hurwitz_n3.toml", "routh_hurwitz_n4.toml", "schur_quadratic.toml"}) {
    INFO(name);
    const auto f = example(name);
    const auto v = proved(f, 20, proofs::Backend::all);
    CHECK(v.strength == stabgeom::proofs::Strength::proved);
    for (const auto& p : v.parts) {
      INFO(p.label);
      CHECK(has_prefix(p.agreed, "qepcad B 1.74 (lienard-chipart)"));
    }
    // Alone, QEPCAD B proves them too, and says that nobody re-checked it.
    const auto alone = proofs::prove_part(f.instances.front().parts.front(), options(20, 50, proofs::Backend::qepcad));
    CHECK(alone.strength == stabgeom::proofs::Strength::proved);
    CHECK(alone.backend.rfind("qepcad B ", 0) == 0);
    CHECK(alone.agreed.empty());
    CHECK(alone.reason.find("no other back-end was asked") != std::string::npos);
  }
  // A false claim: QEPCAD B decides that a counterexample exists, which is no certificate:
  // alone, it never lets the sampling verdict say "confirmed".
  const auto wrong = example("routh_hurwitz_wrong.toml");
  const auto& forward = wrong.instances.front().parts.front();
  const auto a = solve::qepcad_part(forward, 20);
  CHECK(a.answer == solve::Answer::exists);
  CHECK(a.qepcad.find("(E a0)(E a1)(E a2)(E a3)") != std::string::npos);
  const auto v = proofs::prove_part(forward, options(20, 50, proofs::Backend::qepcad));
  CHECK(v.verdict != stabgeom::proofs::Outcome::confirmed);
  CHECK(v.reason.find("qepcad B 1.74 (lienard-chipart): exists after") != std::string::npos);
  // Integer parameters are beyond QEPCAD B's reals: unsupported, with the reason.
  const auto ints = text("k = { range = [1, 3], integer = true }\nx = { range = [0, 1], linear = true }\n", "P = \"s + x + k\"\n",
                         "conclusion = \"stable(P)\"\n");
  const auto u = solve::qepcad_part(ints.instances.front().parts.front(), 5);
  CHECK(u.answer == solve::Answer::unsupported);
  CHECK(u.note.find("integer parameters") != std::string::npos);
}

TEST_CASE("a disagreement between Z3 and QEPCAD B is an internal error", "[proofs][prove]") {
  // QEPCAD B broken to find a counterexample to everything; Z3 proves Routh-Hurwitz.
  const auto f = example("routh_hurwitz_n3.toml");
  const auto& part = f.instances.front().parts.front();
  auto o = options(20);
  o.strategy = proofs::Strategy::unless_sat(
      proofs::Strategy::race({ask(proofs::z3_prover(solve::Encoding::lienard_chipart)), ask(proofs::z3_prover(solve::Encoding::routh))}),
      ask(std::make_shared<Liar>(solve::Answer::exists, "qepcad")));
  std::string message;
  try {
    proofs::prove_part(part, o);
  } catch (const stabgeom::InternalError& e) {
    message = e.what();
  }
  CHECK(message.find("the decision procedures disagree") != std::string::npos);
  CHECK(message.find("qepcad (lying) (lienard-chipart): exists") != std::string::npos);
  const auto at = message.find("both inputs are in ");
  REQUIRE(at != std::string::npos);
  const std::filesystem::path saved = message.substr(at + 19);
  CHECK(std::filesystem::exists(saved / "z3.lienard-chipart.smt2"));
  CHECK(std::filesystem::exists(saved / "qepcad.lienard-chipart.qepcad"));
  std::filesystem::remove_all(saved);
  CHECK(proofs::prove_part(part, options(20, 50, proofs::Backend::z3)).strength == stabgeom::proofs::Strength::proved);
}

TEST_CASE("a degree family's verdict is summarised per degree, in runs", "[proofs][prove]") {
  const proofs::Claim* stodola = proofs::find_claim("nik23.stodola");
  REQUIRE(stodola);
  REQUIRE(stodola->parts);
  const auto v = proved(*stodola->parts, 20, proofs::Backend::z3);
  CHECK(v.verdict == stabgeom::proofs::Outcome::refuted);
  CHECK(proofs::degree_summary(v) == "proved for n = 1 … 2 (" + solve::z3_version() + "); refuted for n = 3 … 8");
  // Within a degree the weakest part decides: an iff proved one way, sampled the other.
  proofs::Verdict mixed;
  for (const auto& [n, s] : {std::pair{3L, proofs::Strength::proved}, {3L, proofs::Strength::exact_instances},
                             {4L, proofs::Strength::exact_instances}, {5L, proofs::Strength::proved}}) {
    proofs::PartVerdict p;
    p.families = {{"n", n}};
    p.verdict = proofs::Outcome::confirmed;
    p.strength = s;
    p.backend = s == proofs::Strength::proved ? "z3 4.8.12" : "";
    mixed.parts.push_back(p);
  }
  CHECK(proofs::degree_summary(mixed) == "exact-instances for n = 3 … 4; proved for n = 5 (z3 4.8.12)");
}

namespace {

// A quartic's (a0, a1) plane, a2 and a3 in the box: `claim` is the [claim] table.
proofs::FileClaim quartic_plane(const std::string& params, const std::string& polynomial, const std::string& claim) {
  return proofs::load_claim_text("id = \"t.region\"\nstatement = \"s\"\n[parameters]\n" + params + "[polynomials]\nP = \"" +
                                     polynomial + "\"\nH = \"2*s^2 + a3*s + a2\"\n[plane]\naxes = [0, 1]\n[claim]\n" + claim,
                                 "t.toml");
}

}  // namespace

TEST_CASE("real_simple_roots and interlaced are existential both ways: proved, refuted, re-checked", "[proofs][prove][qepcad]") {
  // A quadratic's roots are real and simple iff its discriminant is positive: both
  // directions use both polarities (the roots as variables; a complex or a double root).
  const auto quadratic = text("b = [-4, 4]\nc = [-4, 4]\n", "Q = \"s^2 + b*s + c\"\n",
                              "conclusion = \"real_simple_roots(Q) iff b^2 > 4*c\"\n");
  const auto v = proved(quadratic, 20, proofs::Backend::all);
  CHECK(v.strength == stabgeom::proofs::Strength::proved);
  for (const auto& p : v.parts) {
    INFO(p.label);
    CHECK(p.strength == stabgeom::proofs::Strength::proved);
    CHECK(has_prefix(p.agreed, "z3 4"));
    CHECK(has_prefix(p.agreed, "qepcad B 1.74 (lienard-chipart)"));
  }
  // s^3 - p s has the roots 0 and +-sqrt p: three real ones for p > 0, a triple one at p = 0.
  const auto cubic = text("p = [-4, 4]\n", "Q = \"s^3 - p*s\"\n", "conclusion = \"real_simple_roots(Q) iff p > 0\"\n");
  CHECK(proved(cubic).strength == stabgeom::proofs::Strength::proved);
  // The roots +-1 and those of a monic quadratic alternate iff exactly one of the latter
  // lies between -1 and 1; a sign change at one end alone does not say so.
  const auto inter = [&](const std::string& conclusion) {
    return text("b = [-4, 4]\nc = [-4, 4]\n", "P = \"s^2 - 1\"\nQ = \"s^2 + b*s + c\"\n",
                "conclusion = \"" + conclusion + "\"\n");
  };
  CHECK(proved(inter("interlaced(P, Q) iff Q(1)*Q(-1) < 0")).strength == stabgeom::proofs::Strength::proved);
  refuted_through_model(inter("interlaced(P, Q) iff Q(1) < 0"));
  // Real roots need not be negative: z3's model is rationalised and certified exactly.
  refuted_through_model(text("b = [-4, 4]\nc = [-4, 4]\n", "Q = \"s^2 + b*s + c\"\n",
                             "hypotheses = \"real_simple_roots(Q)\"\nconclusion = \"stable(Q)\"\n"));
}

TEST_CASE("region_empty: non-empty is existential for both back-ends, empty universal for NL-QSAT and QEPCAD B",
          "[proofs][prove][qepcad]") {
  const std::string box = "a2 = [\"1/64\", 64]\na3 = [\"-1\", 64]\n";
  // Lemma 3.2's necessity at n = 4: a non-empty region makes P-hat stable. The negation
  // asks for some stable point of the plane: Z3 takes its coordinates as variables.
  const auto necessity =
      quartic_plane(box, "s^4 + a3*s^3 + a2*s^2", "hypotheses = \"not region_empty(P)\"\nconclusion = \"stable(H)\"\n");
  const auto& part = necessity.instances.front().parts.front();
  const auto z = solve::prove_part(part, solve::Encoding::lienard_chipart, 20);
  CHECK(z.answer == solve::Answer::unsat);
  CHECK(z.smt2.find("k1_some0") != std::string::npos);
  CHECK(z.smt2.find("forall") == std::string::npos);
  CHECK(z.smt2.find("(check-sat-using qfnra-nlsat)") != std::string::npos);
  const auto v = proved(necessity, 20, proofs::Backend::all);
  CHECK(v.strength == stabgeom::proofs::Strength::proved);
  CHECK(has_prefix(v.agreed, "z3 4.8.12 (routh)"));
  CHECK(has_prefix(v.agreed, "qepcad B 1.74 (lienard-chipart)"));

  // "The region is non-empty for every a2, a3 > 0": the negation needs every point of the
  // plane unstable. Z3 binds the plane's coordinates by a forall and runs NL-QSAT; QEPCAD B
  // quantifies them universally. The Routh table's auxiliary variables would sit outside
  // that forall (one table for every point): that encoding says why it cannot.
  const std::string positive = "a2 = [\"1/64\", 64]\na3 = [\"1/64\", 64]\n";
  const auto nonempty = quartic_plane(positive, "s^4 + a3*s^3 + a2*s^2", "conclusion = \"not region_empty(P)\"\n");
  const auto& all = nonempty.instances.front().parts.front();
  const auto u = solve::prove_part(all, solve::Encoding::routh, 20);
  CHECK(u.answer == solve::Answer::unsupported);
  CHECK(u.note.find("auxiliary variables") != std::string::npos);
  const auto l = solve::prove_part(all, solve::Encoding::lienard_chipart, 20);
  CHECK(l.answer == solve::Answer::unsat);
  CHECK(l.smt2.find("(forall ((k1_every0 Real) (k2_every0 Real)") != std::string::npos);
  CHECK(l.smt2.find("(check-sat-using nlqsat)") != std::string::npos);
  const auto q = solve::qepcad_part(all, 20);
  CHECK(q.answer == solve::Answer::unsat);
  CHECK(q.qepcad.find("(E a2)(E a3)(A k1every0)(A k2every0)") != std::string::npos);
  const auto w = proved(nonempty, 20, proofs::Backend::all);
  CHECK(w.strength == stabgeom::proofs::Strength::proved);
  CHECK(w.backend.rfind("z3 ", 0) == 0);
  CHECK(has_prefix(w.agreed, "qepcad B 1.74 (lienard-chipart)"));

  // The same at n = 5 is false (Example 2: empty where a2 >= a3 a4): NL-QSAT's model is a
  // point where every (a0, a1) is unstable, certified by the exact evaluator (QEPCAD B, asked
  // on its own, finds that a counterexample exists; after a model the plan does not ask it).
  const auto quintic = proofs::load_claim_text(
      "id = \"t.region5\"\nstatement = \"s\"\n[parameters]\na2 = [\"1/4\", 4]\na3 = [\"1/4\", 4]\na4 = [\"1/4\", 4]\n"
      "[polynomials]\nP = \"s^5 + a4*s^4 + a3*s^3 + a2*s^2\"\n[plane]\naxes = [0, 1]\n[claim]\n"
      "conclusion = \"not region_empty(P)\"\n",
      "t5.toml");
  const auto& false_part = quintic.instances.front().parts.front();
  CHECK(solve::qepcad_part(false_part, 20).answer == solve::Answer::exists);
  CHECK(solve::prove_part(false_part, solve::Encoding::lienard_chipart, 20).answer == solve::Answer::sat);
  const auto r = proofs::prove_part(false_part, options(20, 50, proofs::Backend::all));
  CHECK(r.verdict == stabgeom::proofs::Outcome::refuted);
  REQUIRE(r.certificate);
  CHECK(r.certificate->evaluation.violated());
  CHECK(r.reason.find("a model of z3 4.8.12 (lienard-chipart") != std::string::npos);

  // Where the degree can change in the plane, or along another root region, no encoding.
  const auto top = proofs::load_claim_text(
      "id = \"t.top\"\nstatement = \"s\"\n[parameters]\nc = [1, 2]\n[polynomials]\nP = \"s^2 + c*s + 1\"\n"
      "[plane]\naxes = [0, 2]\n[claim]\nconclusion = \"not region_empty(P)\"\n",
      "top.toml");
  const auto t = solve::prove_part(top.instances.front().parts.front(), solve::Encoding::lienard_chipart, 5);
  CHECK(t.answer == solve::Answer::unsupported);
  CHECK(t.note.find("can change degree") != std::string::npos);
  const auto sector =
      quartic_plane(positive, "s^4 + a3*s^3 + a2*s^2", "conclusion = \"not region_empty(P, sector(1))\"\n");
  const auto g = solve::prove_part(sector.instances.front().parts.front(), solve::Encoding::lienard_chipart, 5);
  CHECK(g.answer == solve::Answer::unsupported);
  CHECK(g.note.find("only the Hurwitz region") != std::string::npos);
}

TEST_CASE("the built-in table says which functions have an encoding, and the encoder agrees", "[proofs][prove]") {
  namespace formula = stabgeom::proofs::formula;
  // Every id once, every name found again.
  std::set<formula::BuiltinId> ids;
  for (const auto& b : formula::builtins()) {
    INFO(b.name);
    CHECK(ids.insert(b.id).second);
    REQUIRE(formula::builtin_named(b.name));
    CHECK(formula::builtin_named(b.name)->id == b.id);
    CHECK(&formula::builtin_of(b.id) == formula::builtin_named(b.name));
  }
  CHECK_FALSE(formula::builtin_named("no_such_function"));
  // A function the table marks without an encoding leaves its part unsupported, saying so;
  // one it marks with an encoding is decided.
  const std::string cubic = "a0 = [\"1/8\", 8]\na1 = [\"1/8\", 8]\n";
  const std::string p = "P = \"s^3 + s^2 + a1*s + a0\"\n";
  for (const auto& [conclusion, encoded] :
       std::vector<std::pair<std::string, bool>>{{"rhp_roots(P) == 0 implies stable(P)", false},
                                                 {"degree(P) == 3", true},
                                                 {"stable(P) implies coeff(P, 0) > 0", true}}) {
    INFO(conclusion);
    const auto f = text(cubic, p, "conclusion = \"" + conclusion + "\"\n");
    const auto a = solve::prove_part(f.instances.front().parts.front(), solve::Encoding::lienard_chipart, 20);
    CHECK((a.answer != solve::Answer::unsupported) == encoded);
    if (!encoded) CHECK(a.note.find("rhp_roots (no encoding yet)") != std::string::npos);
  }
}
