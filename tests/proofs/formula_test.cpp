// The claim language: parsing and canonical printing, exact evaluation of every construct
// against values derived by hand, the root predicates, degree families and iff claims.
#include <catch2/catch.hpp>

#include "geom/error.hpp"
#include "proofs/claim_file.hpp"
#include "proofs/formula.hpp"
#include "proofs/search.hpp"

namespace proofs = stabgeom::proofs;
namespace formula = stabgeom::proofs::formula;
using proofs::Truth;

namespace {

// A claim file with parameters x, y in [-10, 10], the given [polynomials] and conclusion.
proofs::FileClaim claim_of(const std::string& polynomials, const std::string& conclusion, const std::string& extra = "") {
  const std::string text = "id = \"t.f\"\nstatement = \"s\"\n[parameters]\nx = { range = [-10, 10], linear = true }\n"
                           "y = { range = [-10, 10], linear = true }\n" +
                           extra + "[polynomials]\n" + polynomials + "\n[claim]\nconclusion = \"" + conclusion + "\"\n";
  return proofs::load_claim_text(text, "t.toml");
}

Truth at(const proofs::FileClaim& f, const std::string& point) {
  return f.claim.evaluate(proofs::parse_point(f.claim, point, "t")).conclusion;
}

// The conclusion at x, y for a claim about P.
Truth decide(const std::string& polynomials, const std::string& conclusion, const std::string& point = "x=1,y=2") {
  return at(claim_of(polynomials, conclusion), point);
}

std::string detail(const std::string& polynomials, const std::string& conclusion, const std::string& point = "x=1,y=2") {
  const auto f = claim_of(polynomials, conclusion);
  return f.claim.evaluate(proofs::parse_point(f.claim, point, "t")).detail;
}

std::string load_error(const std::string& polynomials, const std::string& conclusion) {
  try {
    claim_of(polynomials, conclusion);
  } catch (const stabgeom::Error& e) {
    return e.what();
  }
  return "no error";
}

std::string replaced_conclusion(const std::string& text, const std::string& conclusion) {
  return text.substr(0, text.find("conclusion = \"")) + "conclusion = \"" + conclusion + "\"\n";
}

}  // namespace

TEST_CASE("the canonical printer is fixed spacing and minimal parentheses, and reads back", "[proofs][formula]") {
  const std::pair<const char*, const char*> cases[] = {
      {"a+b*c", "a + b*c"},
      {"(a+b)*c", "(a + b)*c"},
      {"a-(b-c)", "a - (b - c)"},
      {"(a-b)-c", "a - b - c"},
      {"-a^2", "-a^2"},
      {"(-a)^2", "(-a)^2"},
      {"a^-1", "a^(-1)"},
      {"0<a<2*b", "0 < a < 2*b"},
      {"x>0 or y>0 and z>0", "x > 0 or y > 0 and z > 0"},
      {"(x>0 or y>0) and z>0", "(x > 0 or y > 0) and z > 0"},
      {"not not x > 0", "not not x > 0"},
      {"a implies b implies c", "a implies b implies c"},
      {"(a implies b) implies c", "(a implies b) implies c"},
      {"stable(P) iff (x > 0 and y > 0)", "stable(P) iff x > 0 and y > 0"},
      {"0.25 + 1e-3", "1/4 + 1/1000"},
      {"sum(a[k]*s^k, k, 0, n-1)", "sum(a[k]*s^k, k, 0, n - 1)"},
      {"P(s - sigma)", "P(s - sigma)"},
  };
  for (const auto& [in, out] : cases) {
    INFO(in);
    const std::string printed = formula::print(formula::parse(in));
    CHECK(printed == out);
    CHECK(formula::print(formula::parse(printed)) == printed);
  }
}

TEST_CASE("syntax errors name their offset, the reason and what was expected", "[proofs][formula][errors]") {
  auto problem = [](const std::string& text) {
    try {
      formula::parse(text);
    } catch (const formula::Problem& p) {
      return std::to_string(p.pos) + ": " + p.reason;
    }
    return std::string("no error");
  };
  CHECK(problem("a + ") == "4: the text ends where an operand belongs");
  CHECK(problem("a + (b") == "6: expected \")\", found end of text");
  CHECK(problem("a = b") == "2: a lone '='");
  CHECK(problem("a ** 2") == "2: \"**\" is not a power sign here");
  CHECK(problem("x > 0 and") == "9: the text ends where an operand belongs");
  CHECK(problem("a \xE2\x88\x92 b") == "2: a Unicode minus sign \"\xE2\x88\x92\" (U+2212)");
  CHECK(problem("1.2.3") == "0: a malformed number \"1.2.3\"");
  CHECK(problem("1e999") == "0: a decimal exponent beyond 300");
  CHECK(problem(std::string(100, '(') + "a" + std::string(100, ')')).find("nested more than 64 deep") != std::string::npos);
  CHECK(problem(std::string(2001, 'a')) == "0: longer than 2000 characters");
  CHECK(problem("and") == "0: \"and\" where an operand belongs");
}

TEST_CASE("polynomials in s are expanded exactly: products, derivatives, composition", "[proofs][formula]") {
  const std::string defs = "P = \"s^2 + x*s + y\"\nR = \"s - x\"\nM = \"P*R\"\nD = \"diff(P)\"\nH = \"P(s - 1)\"";
  // At x = 1, y = 2: P = s^2 + s + 2, R = s - 1, M = s^3 + s - 2, D = 2s + 1,
  // H = (s - 1)^2 + (s - 1) + 2 = s^2 - s + 2.
  CHECK(decide(defs, "M == s^3 + s - 2") == Truth::yes);
  CHECK(decide(defs, "D == 2*s + 1") == Truth::yes);
  CHECK(decide(defs, "H == s^2 - s + 2") == Truth::yes);
  CHECK(decide(defs, "H == s^2 + s + 2") == Truth::no);
  CHECK(decide(defs, "P(2) == 8 and coeff(M, 1) == 1 and coeff(M, 7) == 0 and degree(M) == 3") == Truth::yes);
  CHECK(detail(defs, "stable(M)").find("M = -2 + s + s^3;") != std::string::npos);
  // Named subexpressions in formulas and polynomials.
  const auto f = claim_of("P = \"s^2 + D*s + 1\"", "D == x*y and stable(P)", "[let]\nD = \"x*y\"\n");
  CHECK(at(f, "x=1,y=2") == Truth::yes);
  CHECK(at(f, "x=-1,y=2") == Truth::no);
  // Not a polynomial in s.
  CHECK(load_error("P = \"1/s\"", "stable(P)").find("t.toml:7:8: a divisor is a polynomial in s, not a scalar") == 0);
  CHECK(load_error("P = \"s^x\"", "stable(P)").find("t.toml:7:8: an exponent is a scalar, not an integer") == 0);
  CHECK(load_error("P = \"x > 0\"", "stable(P)").find("not a polynomial in s: a formula") != std::string::npos);
  CHECK(load_error("P = \"R\"\nR = \"s\"", "stable(P)").find("\"R\" is defined later") != std::string::npos);
  CHECK(load_error("P = \"s\"", "P < 1").find("an order between polynomials in s") != std::string::npos);
  CHECK(load_error("P = \"s\"", "x").find("not a formula: a scalar") != std::string::npos);
}

TEST_CASE("connectives are three-valued and chains hold link by link", "[proofs][formula]") {
  const std::string p = "P = \"s + 1\"";
  CHECK(decide(p, "0 < x < y", "x=1,y=2") == Truth::yes);
  CHECK(decide(p, "0 < x < y", "x=2,y=2") == Truth::no);
  CHECK(decide(p, "0 < x < y", "x=0,y=2") == Truth::no);
  CHECK(decide(p, "x <= y == 2 != x", "x=1,y=2") == Truth::yes);
  CHECK(decide(p, "x > 5 or y > 1") == Truth::yes);
  CHECK(decide(p, "x > 5 or y > 5") == Truth::no);
  CHECK(decide(p, "x > 5 implies y > 5") == Truth::yes);
  CHECK(decide(p, "x > 0 implies y > 5") == Truth::no);
  CHECK(decide(p, "(x > 0) iff (y > 0)") == Truth::yes);
  CHECK(decide(p, "(x > 0) iff (y > 5)") == Truth::no);
  CHECK(decide(p, "not (x > 0) or false") == Truth::no);
  CHECK(decide(p, "true and stable(P)") == Truth::yes);
}

TEST_CASE("the root predicates decide exactly, at their boundaries too", "[proofs][formula]") {
  auto roots = [](const std::string& p, const std::string& f) { return decide("P = \"" + p + "\"", f); };
  // Schur: roots +-1/2 inside; s - 1 and s^2 + 1 on the circle; 2 s^2 + 1 (roots +-j/sqrt 2) inside.
  CHECK(roots("s^2 - 1/4", "schur_stable(P)") == Truth::yes);
  CHECK(roots("s - 1", "schur_stable(P)") == Truth::no);
  CHECK(roots("s + 1", "schur_stable(P)") == Truth::no);
  CHECK(roots("s^2 + 1", "schur_stable(P)") == Truth::no);
  CHECK(roots("2*s^2 + 1", "schur_stable(P)") == Truth::yes);
  CHECK(roots("(s - 1/2)*(s + 3/2)", "schur_stable(P)") == Truth::no);
  // Shift: the root -2 is left of -1, the root -1 is not.
  CHECK(roots("s + 2", "shifted_stable(P, 1)") == Truth::yes);
  CHECK(roots("s + 1", "shifted_stable(P, 1)") == Truth::no);
  CHECK(roots("s - 1", "shifted_stable(P, -2)") == Truth::yes);
  // Sector: the roots -1 +- j have |Im| = |Re|, on the ray for mu = 1, inside for mu = 2.
  CHECK(roots("s^2 + 2*s + 2", "sector_stable(P, 1)") == Truth::no);
  CHECK(roots("s^2 + 2*s + 2", "sector_stable(P, 2)") == Truth::yes);
  CHECK(roots("(s + 1)*(s + 3)", "sector_stable(P, 1/100)") == Truth::yes);
  // Counts: s^2 - 1 has one root on each side; s^3 + s has 0 and +-j on the axis.
  CHECK(roots("s^2 - 1", "rhp_roots(P) == 1 and lhp_roots(P) == 1 and axis_roots(P) == 0") == Truth::yes);
  CHECK(roots("s^3 + s", "axis_roots(P) == 3 and degree(P) == 3") == Truth::yes);
  // Real and simple: (s - 1)(s - 2) and x s^2 - 1 at x = 1; not the double root of (s - 1)^2
  // nor s^2 + 1; a constant has no roots to fail; x s^2 + s - 1 at x = 0 is the line s - 1.
  CHECK(roots("(s - 1)*(s - 2)", "real_simple_roots(P)") == Truth::yes);
  CHECK(roots("(s - 1)^2*(s + 3)", "real_simple_roots(P)") == Truth::no);
  CHECK(roots("s^2 + 1", "real_simple_roots(P)") == Truth::no);
  CHECK(roots("(s - 1/3)*(s - 1/3 - 1/1000000)*(s + 7)", "real_simple_roots(P)") == Truth::yes);
  CHECK(roots("3", "real_simple_roots(P)") == Truth::yes);
  CHECK(decide("P = \"x*s^2 + s - 1\"", "real_simple_roots(P) and degree(P) == 1", "x=0,y=0") == Truth::yes);
  // Interlaced: real, simple roots that strictly alternate, either one first.
  auto both = [](const std::string& p, const std::string& q) {
    return decide("P = \"" + p + "\"\nQ = \"" + q + "\"", "interlaced(P, Q)");
  };
  CHECK(both("s^2 - 1", "s") == Truth::yes);
  CHECK(both("s^2 - 1", "s - 2") == Truth::no);
  CHECK(both("(s - 1)*(s - 3)", "(s - 2)*(s - 4)") == Truth::yes);
  CHECK(both("(s - 2)*(s - 4)", "(s - 1)*(s - 3)") == Truth::yes);
  CHECK(both("(s - 1)*(s - 2)", "(s - 3)*(s - 4)") == Truth::no);
  CHECK(both("(s - 1)*(s - 4)", "(s - 2)*(s - 3)") == Truth::no);
  CHECK(both("s^2 - 1", "s - 1") == Truth::no);  // a common root
  CHECK(both("(s - 1)^2", "s") == Truth::no);    // a double root
  CHECK(both("s^2 + 1", "s") == Truth::no);
  CHECK(both("3", "s - 5") == Truth::yes);
  CHECK(both("3", "(s - 1)*(s - 2)") == Truth::no);
  // Roots 10^-6 apart still alternate: 1/3 < 1/3 + 10^-6 < 1/3 + 2 10^-6.
  CHECK(both("(s - 1/3)*(s - 1/3 - 2/1000000)", "s - 1/3 - 1/1000000") == Truth::yes);
  // The degree at the point: x s^2 + s + 1 at x = 0 is the stable s + 1.
  CHECK(decide("P = \"x*s^2 + s + 1\"", "degree(P) == 1 and stable(P)", "x=0,y=0") == Truth::yes);
  CHECK(load_error("P = \"s\"", "sector_stable(P)").find("sector_stable with 1 arguments") != std::string::npos);
}

TEST_CASE("an iff is judged as its two directions, each reported", "[proofs][formula]") {
  // s^2 + x s + y is stable iff x > 0 and y > 0. So "=>" holds (then x y > 0), and "<="
  // fails at x = y = -1: s^2 - s - 1 has a root in the right half-plane.
  const auto f = claim_of("P = \"s^2 + x*s + y\"", "stable(P) iff x*y > 0");
  REQUIRE(f.instances.size() == 1);
  REQUIRE(f.instances[0].parts.size() == 2);
  CHECK(f.instances[0].parts[0].direction == "=>");
  CHECK(f.instances[0].parts[1].direction == "<=");
  CHECK(at(f, "x=-1,y=-1") == Truth::no);
  const proofs::Claim* worst = nullptr;
  const auto v = proofs::judge_file_claim(f, [](const proofs::Claim& c) { return proofs::verify_search(c, {1, 100, 1}); }, worst);
  CHECK(v.verdict == stabgeom::proofs::Outcome::refuted);
  REQUIRE(v.parts.size() == 2);
  CHECK(v.parts[0].verdict == stabgeom::proofs::Outcome::confirmed);
  CHECK(v.parts[1].verdict == stabgeom::proofs::Outcome::refuted);
  CHECK(worst == &f.instances[0].parts[1].claim);
  REQUIRE(v.certificate);
  CHECK(worst->evaluate(v.certificate->point).violated());
}

TEST_CASE("a degree family is one claim judged per n, with indexed parameters and sums", "[proofs][formula]") {
  const std::string text = R"toml(id = "t.family"
statement = "s"
[parameters]
n = { range = [2, 5], integer = true }
a = { range = [1, 2], indices = [0, "n - 1"] }
[polynomials]
P = "s^n + sum(a[k]*s^k, k, 0, n - 1)"
[claim]
conclusion = "degree(P) == n and coeff(P, 0) == a[0] and (n < 5 or not stable(P) or stable(P))"
)toml";
  const auto f = proofs::load_claim_text(text, "t.toml");
  REQUIRE(f.instances.size() == 4);
  CHECK(f.instances[0].label == "n = 2");
  CHECK(f.instances[3].label == "n = 5");
  const auto& c5 = f.instances[3].whole;
  REQUIRE(c5.parameters.size() == 6);  // n, a[0] ... a[4]
  CHECK(c5.parameters[0].name == "n");
  CHECK(c5.parameters[5].name == "a[4]");
  const std::string point = "n=5,a[0]=1,a[1]=2,a[2]=1,a[3]=2,a[4]=1";
  CHECK(&f.instance_for(point) == &f.instances[3].whole);
  CHECK(c5.evaluate(proofs::parse_point(c5, point, "t")).conclusion == Truth::yes);
  CHECK_THROWS_AS(f.instance_for("n=9"), stabgeom::Error);
  // The claim's verdict is the worst of its degrees: n = 2, 3 stable (all a > 0), so
  // "stable(P)" holds there; not at every point for n = 4, 5.
  const auto g = proofs::load_claim_text(replaced_conclusion(text, "stable(P)"), "t.toml");
  const proofs::Claim* worst = nullptr;
  const auto v = proofs::judge_file_claim(g, [](const proofs::Claim& c) { return proofs::verify_search(c, {1, 100, 1}); }, worst);
  REQUIRE(v.parts.size() == 4);
  CHECK(v.parts[0].verdict == stabgeom::proofs::Outcome::confirmed);  // n = 2: a0 + a1 s + s^2, positive coefficients
  CHECK(v.parts[1].verdict == stabgeom::proofs::Outcome::refuted);    // n = 3: a2 a1 > a0 fails at a2 = a1 = 1, a0 = 2
  CHECK(v.verdict == stabgeom::proofs::Outcome::refuted);
  CHECK(v.reason.rfind("n = 3: ", 0) == 0);
  // An index outside the declared indices is an error of the file, named at load.
  CHECK_THROWS_WITH(proofs::load_claim_text(replaced_conclusion(text, "a[n] > 0"), "t.toml"),
                    Catch::Contains("an index outside the parameter's indices") && Catch::Contains("at n = 2"));
}
