// Claim files: the examples' verdicts, agreement with the built-in catalogue, and bad input.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>

#include "geom/error.hpp"
#include "proofs/claim_file.hpp"
#include "proofs/search.hpp"
#include "tests/support/seed.hpp"

namespace proofs = stabgeom::proofs;
using stabgeom::Q;

namespace {

const std::string kBase = R"(id = "t.x"
statement = "s"
[parameters]
a = ["0", "1"]
[polynomial]
coefficients = ["a", 1]
[claim]
conclusion = "stable"
)";

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  const auto p = s.find(from);
  REQUIRE(p != std::string::npos);
  return s.replace(p, from.size(), to);
}

std::string error_of(const std::string& text) {
  try {
    proofs::load_claim_text(text, "t.toml");
  } catch (const stabgeom::Error& e) {
    CHECK(e.id() == "bad-claim-file");
    return e.what();
  }
  return "no error";
}

std::vector<std::string> example_files(const std::string& dir = STABGEOM_EXAMPLES) {
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.path().extension() == ".toml") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace

// A claim file judged by the search (seed 1, one thread); `worst` is the part whose verdict
// decided it.
proofs::Verdict judged(const proofs::FileClaim& f, long budget, const proofs::Claim*& worst) {
  return proofs::judge_file_claim(f, [&](const proofs::Claim& c) { return proofs::verify_search(c, {1, budget, 1}); }, worst);
}

proofs::Verdict judged(const proofs::FileClaim& f, long budget = 200) {
  const proofs::Claim* worst = nullptr;
  return judged(f, budget, worst);
}

TEST_CASE("every example claim file gets the verdict it expects", "[proofs][claim-files]") {
  const auto files = proofs::load_claim_files(example_files());
  REQUIRE(files.size() >= 20);
  int refuted = 0;
  for (const auto& f : files) {
    INFO(f.path);
    REQUIRE(f.expect);
    // A refutation needs the full budget to be found. A confirmation at fewer points (the
    // sanitizer pass's scale; 100 is the least at which every example's hypothesis holds
    // often enough to confirm: shifted_cubic needs 80 since a quarter of the draws go to
    // the boundaries) still checks that nothing true is refuted.
    const long budget = *f.expect == proofs::Outcome::confirmed ? stabgeom::test::scaled(200, 100) : 200;
    const proofs::Claim* worst = nullptr;
    const auto v = judged(f, budget, worst);
    CHECK(v.verdict == *f.expect);
    if (v.certificate) {
      ++refuted;
      CHECK(worst->evaluate(v.certificate->point).violated());
      CHECK(v.certificate->recheck.rfind("stabgeom check " + f.path + " --params ", 0) == 0);
      // The re-check command's point, read back as the CLI reads it, is violated too.
      std::string params = v.certificate->recheck.substr(v.certificate->recheck.find("--params ") + 9);
      if (params.front() == '\'') params = params.substr(1, params.size() - 2);
      const proofs::Claim& whole = f.instance_for(params);
      CHECK(whole.evaluate(proofs::parse_point(whole, params, "t")).violated());
    }
  }
  CHECK(refuted >= 5);  // true and false ones
}

TEST_CASE("the near-miss claim files get their verdicts by sampling alone", "[proofs][claim-files][samplers]") {
  // examples/near-misses: true theorems and their near-misses (a condition dropped, a strict
  // inequality made non-strict), their truths derived by hand in each file. Without any
  // prover: the false ones are refuted by the boundary draws, at the default budget.
  const auto files = proofs::load_claim_files(example_files(std::string(STABGEOM_EXAMPLES) + "/near-misses"));
  REQUIRE(files.size() >= 20);
  int refuted = 0, confirmed = 0;
  for (const auto& f : files) {
    INFO(f.path);
    REQUIRE(f.expect);
    // The full budget in every pass: jury_cubic's hypothesis holds at 1 point of 200 (its
    // sampler does not reach it), so fewer points would leave it inconclusive.
    const long budget = 200;
    const proofs::Claim* worst = nullptr;
    const auto v = judged(f, budget, worst);
    CHECK(v.verdict == *f.expect);
    if (v.certificate) CHECK(worst->evaluate(v.certificate->point).violated());
    (*f.expect == proofs::Outcome::refuted ? refuted : confirmed) += 1;
  }
  CHECK(refuted >= 10);
  CHECK(confirmed >= 10);
}

TEST_CASE("claim files that restate catalogue claims get the built-in verdicts", "[proofs][claim-files]") {
  const std::map<std::string, std::string> same = {
      {"stodola_cubic.toml", "nik23.stodola"},        {"n5_mu2.toml", "nik22.n5.mu2"},
      {"n5_lemma2_necessary.toml", "nik22.n5.lemma2.necessary"}, {"n4_convex.toml", "nik22.lemma3"},
      {"sec2b_nonconvex.toml", "nik23.sec2b.nonconvex"}, {"n6_lemma2_necessary.toml", "nik22.n6.lemma2.necessary"},
      {"n4_lemma1.toml", "nik22.n4.lemma1"},          {"kuznetsov_n4.toml", "nik23.kuznetsov-nikolaev"},
      {"stodola_corrected_n3.toml", "nik23.stodola.corrected"}, {"n5_sup_a0.toml", "nik22.sup-point"}};
  for (const auto& [file, id] : same) {
    INFO(file << " ~ " << id);
    const auto f = proofs::load_claim_files({std::string(STABGEOM_EXAMPLES) + "/" + file});
    const proofs::Claim* builtin = proofs::find_claim(id);
    REQUIRE(builtin);
    const auto expected = builtin->parts ? judged(*builtin->parts, 30) : proofs::verify_search(*builtin, {1, 30, 1});
    CHECK(judged(f[0], 30).verdict == expected.verdict);
  }
}

TEST_CASE("a claim file decides its terms exactly", "[proofs][claim-files]") {
  // a0 + a1 s + 2 s^2 + s^3 (n3_wedge): stable iff 0 < a0 < 2 a1.
  const auto f = proofs::load_claim_files({std::string(STABGEOM_EXAMPLES) + "/n3_wedge.toml"});
  const auto& c = f[0].claim;
  auto at = [&](const char* a0, const char* a1) { return c.evaluate(proofs::parse_point(c, std::string("a0=") + a0 + ",a1=" + a1, "t")); };
  CHECK(at("1", "1").conclusion == proofs::Truth::yes);
  CHECK(at("2", "1").hypothesis == proofs::Truth::no);   // a0 = 2 a1: the boundary
  CHECK(at("-1", "1").hypothesis == proofs::Truth::no);
  REQUIRE(c.margin);
  CHECK(c.margin({1.0, 1.0}) < 0);  // not violated
}

TEST_CASE("malformed claim files are errors with file:line:column, reason and expectation", "[proofs][claim-files][errors]") {
  CHECK(error_of("id = \"t.x\"\nstatement = \"s\"\n[parameters\n") ==
        "t.toml:3:12: not valid TOML: Error while parsing table header: expected ']', saw '\\n' (expected a TOML claim "
        "file (see examples/)) [bad-claim-file]");
  CHECK(error_of(replaced(kBase, "[\"a\", 1]", "[\"b\", 1]")) ==
        "t.toml:6:18: an unknown name \"b\" (read \"b\"; expected s, a declared name (a) or a function such as stable(P)) "
        "[bad-claim-file]");
  CHECK(error_of(replaced(kBase, "[\"0\", \"1\"]", "[\"1\", \"0\"]")) ==
        "t.toml:4:5: an inverted range (lo > hi) (read \"[...]\"; expected [lo, hi] with lo <= hi) [bad-claim-file]");
  CHECK(error_of(replaced(kBase, "[\"0\", \"1\"]", "[]")) ==
        "t.toml:4:5: not a range (read \"[...]\"; expected [lo, hi] with lo <= hi, exact rationals) [bad-claim-file]");
  CHECK(error_of(replaced(kBase, "[\"a\", 1]", "[\"1/0\", 1]")) ==
        "t.toml:6:20: a division by zero (read \"1/0\"; expected a non-zero divisor) [bad-claim-file]");
  CHECK(error_of(replaced(kBase, "statement = \"s\"", "statement = 3")) ==
        "t.toml:2:13: wrong type: not a string (read \"3\"; expected a string) [bad-claim-file]");
  CHECK(error_of(replaced(kBase, "\"stable\"", "\"stabel\"")).rfind("t.toml:8:15: an unknown name \"stabel\"", 0) == 0);
  CHECK(error_of(replaced(kBase, "\"stable\"", "\"region_convex\"")) ==
        "t.toml:8:15: region and curve predicates need a plane or a section (read \"region_convex\"; expected a [plane] or "
        "[section] table) [bad-claim-file]");
  CHECK(error_of(replaced(kBase, "[\"a\", 1]", "[\"sin(a)\", 1]")).find("no function \"sin\"") != std::string::npos);
  CHECK(error_of(replaced(kBase, "[\"a\", 1]", "[\"a^1000\", 1]")).find("an exponent beyond 256") != std::string::npos);
  CHECK(error_of(replaced(kBase, "[\"a\", 1]", "[\"num__0 + 5\", 1]")).find("an unknown name \"num__0\"") != std::string::npos);
  CHECK(error_of(replaced(kBase, "[\"0\", \"1\"]", "[\"0\", \"1/0\"]")).find("4:11: not an exact rational") !=
        std::string::npos);
  CHECK(error_of(replaced(kBase, "id = \"t.x\"", "id = \"nik23.stodola\"")).find("the id of a built-in claim") !=
        std::string::npos);
  CHECK(error_of(kBase + "extra = 1\n") ==
        "t.toml:9:9: unknown key (read \"extra\"; expected hypotheses, conclusion, split, uses, lemma) [bad-claim-file]");
  std::string big = "[";
  for (int i = 0; i < 70; ++i) big += "\"a\", ";
  big += "1]";
  CHECK(error_of(replaced(kBase, "[\"a\", 1]", big)).find("the degree is too large (read \"70\"; expected degree at most 64)") !=
        std::string::npos);
  CHECK(error_of(replaced(kBase, "conclusion = \"stable\"", "conclusion = []")).find("an empty conclusion") !=
        std::string::npos);
  CHECK(error_of(std::string(2 << 20, '#')).find("the file is too large") != std::string::npos);
  // An expression that only degenerates at some points: loads, and those points are undecided.
  const auto f = proofs::load_claim_text(replaced(kBase, "[\"a\", 1]", "[\"1/(a - 1/2)\", 1]"), "t.toml");
  CHECK_THROWS_AS(f.claim.evaluate(proofs::parse_point(f.claim, "a=1/2", "t")), stabgeom::Error);
}

TEST_CASE("the fixes of the claim-language issue, one by one", "[proofs][claim-files][errors]") {
  // Unknown keys in [polynomial], [plane] and [section] are errors, not ignored.
  CHECK(error_of(replaced(kBase, "coefficients = [\"a\", 1]", "coefficients = [\"a\", 1]\ncoeficients = 2")) ==
        "t.toml:7:15: unknown key (read \"coeficients\"; expected coefficients) [bad-claim-file]");
  CHECK(error_of(kBase + "[plane]\naxes = [0, 1]\naxis = 1\n").find("t.toml:11:8: unknown key (read \"axis\"") == 0);
  CHECK(error_of(replaced(kBase, "[claim]", "[section]\np0 = [1, 1]\np1 = [1]\np2 = [0, 1]\np3 = [1]\n[claim]"))
            .find("t.toml:11:6: unknown key (read \"p3\"") == 0);
  // A [section] claim needs no [polynomial].
  const auto sec = proofs::load_claim_text(
      "id = \"t.s\"\nstatement = \"s\"\n[section]\np0 = \"s^2 + 1\"\np1 = [1]\np2 = \"s\"\n[claim]\nconclusion = "
      "\"not region_empty\"\n",
      "t.toml");
  // s^2 + k2 s + (1 + k1) is stable iff k2 > 0 and k1 > -1: not empty.
  CHECK(sec.claim.evaluate(proofs::parse_point(sec.claim, "", "t")).conclusion == proofs::Truth::yes);
  // A parameter-free claim: one evaluation, proved by it, and a re-check command that runs.
  const auto one = proofs::load_claim_text(
      "id = \"t.one\"\nstatement = \"s\"\n[polynomials]\nP = \"(s + 1)^3\"\n[claim]\nconclusion = \"stable(P)\"\n", "t.toml");
  const auto v1 = proofs::verify_random(one.claim, {1, 200});
  CHECK(v1.verdict == stabgeom::proofs::Outcome::confirmed);
  CHECK(v1.strength == stabgeom::proofs::Strength::proved);
  CHECK(v1.instances == 1);
  const auto bad1 = proofs::load_claim_text(
      "id = \"t.one\"\nstatement = \"s\"\n[polynomials]\nP = \"(s - 1)^3\"\n[claim]\nconclusion = \"stable(P)\"\n", "t.toml");
  const auto v2 = proofs::verify_random(bad1.claim, {1, 200});
  REQUIRE(v2.certificate);
  CHECK(v2.certificate->recheck == "stabgeom check t.toml");
  // Every point undecided: the reason says so, not that the hypothesis failed.
  const auto undecided = proofs::load_claim_text(replaced(kBase, "[\"a\", 1]", "[\"1/(a - a)\", 1]"), "t.toml");
  const auto v3 = proofs::verify_random(undecided.claim, {1, 20});
  CHECK(v3.verdict == stabgeom::proofs::Outcome::inconclusive);
  CHECK(v3.reason.find("the hypothesis was undecided at 20 of the 20 points drawn") != std::string::npos);
  // A leading coefficient that vanishes where the hypotheses fail is no error there.
  const auto lead = proofs::load_claim_text(
      replaced(replaced(kBase, "[\"a\", 1]", "[1, 1, \"a\"]"), "[claim]", "[claim]\nhypotheses = \"a > 0\""), "t.toml");
  CHECK(lead.claim.evaluate(proofs::parse_point(lead.claim, "a=0", "t")).hypothesis == proofs::Truth::no);
  // Decimals are exact in files, as in --params.
  const auto dec = proofs::load_claim_text(replaced(kBase, "[\"a\", 1]", "[\"a - 0.25\", 1]"), "t.toml");
  CHECK(dec.claim.evaluate(proofs::parse_point(dec.claim, "a=1/4", "t")).detail.find("P = s;") != std::string::npos);
  // An unterminated string is named as one.
  CHECK(error_of("id = \"t.x\"\nstatement = \"s\n[parameters]\n").find("t.toml:2:15: an unterminated string") == 0);
}

TEST_CASE("every fuzz input ever kept loads or is refused with a clear error", "[proofs][claim-files][regression]") {
  // fuzz/corpus: the seed corpus: bad_*.toml must be refused (each for its own reason),
  // every other file must load; fuzz/crashes: every input that ever crashed the loader
  // under libFuzzer (fuzz/README.md), kept as regressions: refused or loaded, never a crash.
  int inputs = 0, refused = 0;
  for (const char* dir : {STABGEOM_FUZZ "/corpus", STABGEOM_FUZZ "/crashes"})
    for (const auto& e : std::filesystem::directory_iterator(dir)) {
      if (!e.is_regular_file() || e.path().filename() == "README.md") continue;
      const std::string name = e.path().filename().string();
      INFO(e.path().string());
      std::ifstream in(e.path(), std::ios::binary);
      const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      const bool must_fail = std::string(dir).ends_with("/corpus") && name.rfind("bad_", 0) == 0;
      const bool must_load = std::string(dir).ends_with("/corpus") && !must_fail;
      try {
        const auto f = proofs::load_claim_text(text, name);
        CHECK_FALSE(f.claim.id.empty());
        CHECK_FALSE(must_fail);
      } catch (const stabgeom::Error& err) {
        CHECK(std::string(err.what()).find("[bad-claim-file]") != std::string::npos);
        CHECK_FALSE(must_load);
        ++refused;
      }
      ++inputs;
    }
  CHECK(inputs >= 30);
  CHECK(refused >= 18);
}

TEST_CASE("the README's first claim file works as the README says", "[proofs][claim-files][readme]") {
  std::ifstream in(STABGEOM_README);
  REQUIRE(in);
  std::string line, text;
  bool inside = false;
  while (std::getline(in, line)) {
    if (line == "```toml") inside = true;
    else if (inside && line == "```") break;
    else if (inside) text += line + "\n";
  }
  REQUIRE_FALSE(text.empty());
  const auto f = proofs::load_claim_text(text, "my_claim.toml");
  REQUIRE(f.expect);
  CHECK(judged(f).verdict == *f.expect);
}

TEST_CASE("the region's exact extremes are compared through their enclosures", "[proofs][claim-files]") {
  // n = 4, a2 = 2, a3 = 3, a4 = 1: the region 0 < a0 < a1 (a2 a3 - a1 a4) / a3^2 has
  // sup a0 = a2^2 / (4 a4) = 1 (at a1 = a2 a3 / 2) and sup a1 = a2 a3 / a4 = 6, inf of both 0.
  auto decide = [](const std::string& term) {
    const std::string text = "id = \"t.sup\"\nstatement = \"s\"\n[parameters]\nd = [\"0\", \"1\"]\n[polynomial]\n"
                             "coefficients = [0, 0, 2, 3, 1]\n[plane]\naxes = [0, 1]\n[claim]\nconclusion = \"" +
                             term + "\"\n";
    const auto f = proofs::load_claim_text(text, "t.toml");
    return f.claim.evaluate(proofs::parse_point(f.claim, "d=1/2", "t")).conclusion;
  };
  CHECK(decide("sup_k1 < 1001/1000") == proofs::Truth::yes);
  CHECK(decide("sup_k1 > 999/1000") == proofs::Truth::yes);
  CHECK(decide("sup_k1 < 999/1000") == proofs::Truth::no);
  CHECK(decide("sup_k2 <= 6001/1000") == proofs::Truth::yes);
  CHECK(decide("sup_k2 >= 5999/1000") == proofs::Truth::yes);
  CHECK(decide("inf_k2 > 1/1000") == proofs::Truth::no);
  // The enclosure of sup a0 = 1 contains 1: an exact equality is not decided this way.
  CHECK(decide("sup_k1 != 1") != proofs::Truth::yes);
}

TEST_CASE("region predicates take the root region as a last argument", "[proofs][claim-files][gamma]") {
  const std::string base = R"(id = "t.gamma"
statement = "s"
[parameters]
c = ["1/2", "2"]
[polynomial]
coefficients = COEFFICIENTS
[plane]
axes = [0, 1]
[claim]
conclusion = "CONCLUSION"
)";
  auto file = [&](const std::string& coefficients, const std::string& conclusion) {
    return replaced(replaced(base, "COEFFICIENTS", coefficients), "CONCLUSION", conclusion);
  };
  auto truth = [&](const std::string& coefficients, const std::string& conclusion, const char* point) {
    const auto f = proofs::load_claim_text(file(coefficients, conclusion), "t.toml");
    return f.claim.evaluate(proofs::parse_point(f.claim, point, "t")).conclusion;
  };
  // s^3 + 3 s^2 + a1 s + a0 in (a0, a1): Hurwitz, the wedge 0 < a0 < 3 a1; with margin c < 1,
  // an affine image of the shifted cubic's wedge: convex either way.
  const std::string cubic = "[0, 0, 3, 1]", quadratic = "[0, 0, 1]";
  CHECK(truth(cubic, "region_convex(P) and region_convex(P, hurwitz())", "c=1") == proofs::Truth::yes);
  CHECK(truth(cubic, "region_convex(P, shift(c)) and region_convex(P, shift(-c))", "c=1/2") == proofs::Truth::yes);
  // s^2 + a1 s + a0 in the sector of slope c: also (1 + c^2) a1^2 > 4 a0, the region above a
  // concave arc, not convex; Schur, a bounded triangle; far off the real axis, no pair of roots.
  CHECK(truth(quadratic, "region_convex(P, sector(c))", "c=1") == proofs::Truth::no);
  CHECK(truth(quadratic, "region_bounded(P, disc(0, 1)) and not region_bounded(P)", "c=1") == proofs::Truth::yes);
  CHECK(truth(quadratic, "region_components(P, shift(c)) == 1 and region_components(P, disc(-2, c)) == 1", "c=1/2") ==
        proofs::Truth::yes);
  CHECK(truth(quadratic, "region_empty(P, disc(c, 1/10))", "c=1") == proofs::Truth::no);
  CHECK(error_of(file(quadratic, "region_empty(P, sector())")) ==
        "t.toml:10:31: sector with 0 arguments (read \"region_empty(P, sector())\"; expected sector(MU)) [bad-claim-file]");
  CHECK(error_of(file(quadratic, "stable(sector(c))")).find("no function \"sector\"") != std::string::npos);
  // A Γ of constants is checked when the file loads, with the place.
  CHECK(error_of(file(quadratic, "region_empty(P, sector(-1))")) ==
        "t.toml:10:31: an invalid root region: the sector's slope MU must be positive (read \"region_empty(P, "
        "sector(-1))\"; expected sector(MU) with MU > 0) [bad-claim-file]");
  CHECK(error_of(file(quadratic, "region_convex(P, disc(0, 1 - 1))")).find("10:32: an invalid root region: the disc's radius") !=
        std::string::npos);
  try {
    truth(quadratic, "region_empty(P, sector(c - 1))", "c=1/2");
    FAIL("a negative slope was accepted");
  } catch (const stabgeom::Error& e) {
    CHECK(e.id() == "bad-gamma");
  }
}

TEST_CASE("split = true judges the conclusion conjunct by conjunct, one part each", "[proofs][claim-files]") {
  const std::string text = R"toml(id = "t.split"
statement = "s"
[parameters]
x = ["1", "2"]
[claim]
conclusion = ["x > 0", "x < 3", "x*x > 3"]
split = true
)toml";
  const proofs::FileClaim f = proofs::load_claim_text(text, "t.toml");
  REQUIRE(f.instances.size() == 1);
  const auto& parts = f.instances.front().parts;
  REQUIRE(parts.size() == 3);
  for (std::size_t j = 0; j < parts.size(); ++j) {
    CHECK(parts[j].label == "conjunct " + std::to_string(j + 1));
    CHECK_FALSE(parts[j].statement.symmetry);
  }
  // Each part's conclusion is its own conjunct: at x = 3/2 the third fails (9/4 < 3), the
  // others hold; the whole claim fails with it.
  const auto at = [](const proofs::Claim& c) { return c.evaluate(proofs::parse_point(c, "x=3/2", "t")); };
  CHECK(at(parts[0].claim).conclusion == stabgeom::Truth::yes);
  CHECK(at(parts[1].claim).conclusion == stabgeom::Truth::yes);
  CHECK(at(parts[2].claim).violated());
  CHECK(at(f.instances.front().whole).violated());
  CHECK(at(proofs::load_claim_text(replaced(text, "split = true", "split = false"), "t.toml").instances.front().whole).violated());
  CHECK(proofs::load_claim_text(replaced(text, "split = true", "split = false"), "t.toml").instances.front().parts.size() == 1);
  // The worst part's verdict is the claim's.
  auto judge = [](const proofs::FileClaim::Part& p) {
    proofs::Verdict v;
    v.verdict = proofs::Outcome::confirmed;
    v.strength = p.label == "conjunct 2" ? proofs::Strength::exact_instances : proofs::Strength::proved;
    v.reason = p.label;
    return v;
  };
  const proofs::Claim* worst = nullptr;
  const proofs::Verdict v = proofs::judge_file_parts(f, judge, worst);
  CHECK(v.strength == proofs::Strength::exact_instances);
  REQUIRE(v.parts.size() == 3);
  CHECK(v.parts[1].label == "conjunct 2");

  // Refused: a value that is no boolean, a conclusion that is no conjunction, an iff.
  CHECK_THAT(error_of(replaced(text, "split = true", "split = \"yes\"")),
             Catch::Contains("t.toml:7:9: wrong type: not a boolean"));
  CHECK_THAT(error_of(replaced(text, "conclusion = [\"x > 0\", \"x < 3\", \"x*x > 3\"]", "conclusion = \"x > 0 or x < 3\"")),
             Catch::Contains("t.toml:7:9: split judges the conclusion conjunct by conjunct, and this conclusion is no conjunction"));
  CHECK_THAT(error_of(replaced(text, "conclusion = [\"x > 0\", \"x < 3\", \"x*x > 3\"]", "conclusion = \"x > 0 iff x < 3\"")),
             Catch::Contains("t.toml:7:9: split = true with an iff, which is judged in its two directions already"));
}

TEST_CASE("lemma = \"...\" proves the lemma as a part, then the conclusion from it; a false lemma refutes only itself",
          "[proofs][claim-files]") {
  const std::string text = R"toml(id = "t.lemma"
statement = "s"
[parameters]
x = ["1", "2"]
[claim]
hypotheses = "x > 0"
conclusion = "x*x > 1/2"
lemma = "x > 1/2"
)toml";
  const proofs::FileClaim f = proofs::load_claim_text(text, "t.toml");
  REQUIRE(f.instances.size() == 1);
  const auto& parts = f.instances.front().parts;
  REQUIRE(parts.size() == 2);
  CHECK(parts[0].label == "lemma");
  CHECK(parts[0].lemma);
  CHECK(parts[1].label == "from the lemma");
  CHECK_FALSE(parts[1].lemma);
  // The lemma part concludes the lemma; the other assumes it beside the hypotheses; the whole
  // claim (what check --params evaluates) is the file's, without the lemma.
  REQUIRE(parts[0].statement.conclusion);
  CHECK(proofs::formula::print(*parts[0].statement.conclusion) == "x > 1/2");
  CHECK(parts[0].statement.hypotheses.size() == 1);
  REQUIRE(parts[1].statement.hypotheses.size() == 2);
  CHECK(proofs::formula::print(*parts[1].statement.hypotheses[1]) == "x > 1/2");
  CHECK(proofs::formula::print(*parts[1].statement.conclusion) == "x*x > 1/2");
  const auto at = [](const proofs::Claim& c, const char* p) { return c.evaluate(proofs::parse_point(c, p, "t")); };
  CHECK(at(f.instances.front().whole, "x=3/2").conclusion == stabgeom::Truth::yes);
  CHECK(at(parts[0].claim, "x=3/2").conclusion == stabgeom::Truth::yes);
  CHECK(judged(f).verdict == proofs::Outcome::confirmed);

  // A lemma false in the box: its counterexample is no counterexample to the claim, which holds
  // there, so the claim is inconclusive, never refuted.
  const proofs::FileClaim weak = proofs::load_claim_text(replaced(text, "lemma = \"x > 1/2\"", "lemma = \"x > 3/2\""), "t.toml");
  const proofs::Claim* worst = nullptr;
  const proofs::Verdict v = judged(weak, 200, worst);
  CHECK(v.verdict == proofs::Outcome::inconclusive);
  CHECK_FALSE(v.certificate);
  CHECK_THAT(v.reason, Catch::Contains("lemma: the lemma x > 3/2 is false at x=") &&
                           Catch::Contains(", where the hypotheses hold, so the claim is not proved through it (the claim's "
                                           "conclusion there: true, decided exactly)"));
  REQUIRE(v.parts.size() == 2);
  CHECK(v.parts[0].verdict == proofs::Outcome::inconclusive);
  CHECK(v.parts[1].verdict == proofs::Outcome::confirmed);
  // Where the lemma's counterexample violates the claim too, it refutes the claim.
  const proofs::FileClaim wrong =
      proofs::load_claim_text(replaced(replaced(text, "lemma = \"x > 1/2\"", "lemma = \"x > 3\""), "x*x > 1/2", "x > 5"), "t.toml");
  const proofs::Verdict r = judged(wrong);
  CHECK(r.verdict == proofs::Outcome::refuted);
  REQUIRE(r.certificate);
  CHECK(r.certificate->evaluation.violated());
  CHECK_THAT(r.reason, Catch::Contains("the counterexample to the lemma x > 3 violates the claim too"));

  // Refused: a lemma that is no formula, no string, and a lemma with an iff or a split.
  CHECK_THAT(error_of(replaced(text, "lemma = \"x > 1/2\"", "lemma = \"x + 1\"")), Catch::Contains("t.toml:8:10: not a formula"));
  CHECK_THAT(error_of(replaced(text, "lemma = \"x > 1/2\"", "lemma = [\"x > 1/2\"]")), Catch::Contains("t.toml:8:9: wrong type"));
  CHECK_THAT(error_of(replaced(text, "x*x > 1/2\"", "x*x > 1/2 iff x > 1/2\"")),
             Catch::Contains("t.toml:8:9: a lemma with an iff, which is judged in its two directions already"));
  CHECK_THAT(error_of(replaced(text, "x*x > 1/2\"", "x*x > 1/2 and x < 3\"\nsplit = true")),
             Catch::Contains("t.toml:9:9: a lemma with split = true"));
}

TEST_CASE("uses = [...] cites built-in claims stated in the claim language, and refuses anything else", "[proofs][claim-files]") {
  const std::string text = R"toml(id = "t.uses"
statement = "s"
[parameters]
x = ["1", "2"]
[claim]
conclusion = "x > 0"
uses = ["nik23.hb-phase.rate.every-n"]
)toml";
  const proofs::FileClaim f = proofs::load_claim_text(text, "t.toml");
  CHECK(f.uses == std::vector<std::string>{"nik23.hb-phase.rate.every-n"});
  CHECK(f.instances.front().parts.size() == 1);  // a citation: no part of its own
  const std::string uses = "uses = [\"nik23.hb-phase.rate.every-n\"]";
  CHECK_THAT(error_of(replaced(text, uses, "uses = [\"nik23.nothing\"]")),
             Catch::Contains("t.toml:7:9: no built-in claim has this id"));
  CHECK_THAT(error_of(replaced(text, uses, "uses = [\"nik23.thm3_1\"]")),
             Catch::Contains("t.toml:7:9: a built-in claim stated in C++, whose parts no proof store holds"));
  CHECK_THAT(error_of(replaced(text, uses, "uses = [\"t.uses\"]")), Catch::Contains("t.toml:7:9: the claim's own id"));
  CHECK_THAT(error_of(replaced(text, uses, "uses = \"nik23.hb-phase.rate.every-n\"")),
             Catch::Contains("t.toml:7:8: wrong type: not a list of strings"));
  CHECK_THAT(error_of(replaced(text, uses, "uses = []")), Catch::Contains("t.toml:7:8: not 1 to 16 ids"));
  CHECK_THAT(error_of(replaced(text, uses, "uses = [\"nik23.hb-phase.rate.every-n\", \"nik23.hb-phase.rate.every-n\"]")),
             Catch::Contains("t.toml:7:40: named twice"));
  CHECK_THAT(error_of(replaced(text, uses, "uses = [1]")), Catch::Contains("t.toml:7:9: wrong type"));
  // The catalogue's own citations resolve to data claims (catalogue/data_claims.cpp checks
  // that at start-up, and that no chain of them returns to where it started).
  int citing = 0;
  for (const proofs::Claim& c : proofs::catalogue())
    if (c.parts)
      for (const auto& id : c.parts->uses) {
        const proofs::Claim* used = proofs::find_claim(id);
        REQUIRE(used);
        CHECK(used->parts);
        ++citing;
      }
  CHECK(citing >= 2);
}
