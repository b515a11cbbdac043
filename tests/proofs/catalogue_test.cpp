// The claim model, the built-in catalogue and the random verdicts.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>

#include "geom/error.hpp"
#include "geom/hurwitz.hpp"
#include "proofs/claim.hpp"
#include "proofs/claim_file.hpp"
#include "proofs/predicates.hpp"
#include "proofs/verify.hpp"
#include "tests/support/seed.hpp"

namespace proofs = stabgeom::proofs;
using stabgeom::fraction;
using stabgeom::Q;

namespace {

// Every id of the catalogue of the two source texts (the project's CATALOGUE.md, outside the checkout).
const std::set<std::string> kCatalogueIds = {
    "nik22.sup-point", "nik22.bounded", "nik22.n3.region", "nik22.n4.parabola", "nik22.n4.lemma1", "nik22.n5.mu2",
    "nik22.n5.lemma2", "nik22.n5.a2a1.frequencies", "nik22.n5.a2a1.existence", "nik22.n5.a2a1.curvature",
    "nik22.n6.lemma2", "nik22.n6.control-points", "nik22.lemma3", "nik22.roll.coefficients", "nik22.roll.atmosphere",
    "nik22.roll.approximations", "nik22.roll.example-constants", "nik22.roll.adaptation", "nik23.sec2a.disconnected", "nik23.sec2b.nonconvex",
    "nik23.thm3_1", "nik23.lemma3_2", "nik23.ineq3_8", "nik23.example2", "nik23.example3", "nik23.stmt3_6",
    "nik23.stmt3_7", "nik23.lemma3_11", "nik23.hb-phase", "nik23.thm3_3", "nik23.stodola", "nik23.kuznetsov-nikolaev",
    "nik23.free-coefficient", "gk23.radial", "gk23.radial.oscillation", "gk23.integral"};

// The catalogue id a (sub-)claim id belongs to: the longest prefix that is one.
std::string base_id(const std::string& id) {
  for (std::string s = id;; s = s.substr(0, s.rfind('.'))) {
    if (kCatalogueIds.count(s)) return s;
    if (s.find('.') == std::string::npos) return "";
  }
}

}  // namespace

TEST_CASE("every built-in claim belongs to a catalogue id and is fully described", "[proofs][catalogue]") {
  REQUIRE_FALSE(proofs::catalogue().empty());
  std::set<std::string> seen;
  for (const auto& c : proofs::catalogue()) {
    INFO(c.id);
    CHECK_FALSE(base_id(c.id).empty());
    CHECK(seen.insert(c.id).second);
    CHECK_FALSE(c.source.empty());
    CHECK_FALSE(c.statement.empty());
    CHECK_FALSE(c.reading.empty());
    CHECK_FALSE(c.normalisation.empty());
    CHECK_FALSE(c.parameters.empty());
    CHECK(c.evaluate);
    for (const auto& p : c.parameters) CHECK(p.lo <= p.hi);
    if (c.corrected_by) CHECK(proofs::find_claim(*c.corrected_by) != nullptr);
  }
  // ... and every catalogue id is covered by at least one claim.
  std::set<std::string> covered;
  for (const auto& c : proofs::catalogue()) covered.insert(base_id(c.id));
  for (const auto& id : kCatalogueIds) {
    INFO(id);
    CHECK(covered.count(id) == 1);
  }
}

TEST_CASE("verdicts are reproducible and certificates re-check", "[proofs][verify]") {
  // 24 points a claim; under the sanitizers (scale 0.1) 8, which still refutes 21 claims
  // (24 points: 23; stabgeom verify --all --method random --seed 7): enough to re-check.
  const long budget = stabgeom::test::scaled(24, 8);
  int certificates = 0;
  for (const auto& c : proofs::catalogue()) {
    INFO(c.id);
    const proofs::Verdict a = proofs::verify_random(c, {7, budget});
    const proofs::Verdict b = proofs::verify_random(c, {7, budget});
    CHECK(a.verdict == b.verdict);
    CHECK(a.instances == b.instances);
    CHECK(a.decided == b.decided);
    CHECK((a.verdict == stabgeom::proofs::Outcome::refuted || a.verdict == stabgeom::proofs::Outcome::confirmed || a.verdict == stabgeom::proofs::Outcome::inconclusive));
    CHECK(a.certificate.has_value() == (a.verdict == stabgeom::proofs::Outcome::refuted));
    if (!a.certificate) continue;
    CHECK(a.certificate->point.values == b.certificate->point.values);
    // The printed parameters parse back to the same point, which violates the claim again.
    const std::string params = proofs::format_point(c, a.certificate->point);
    const proofs::Point p = proofs::parse_point(c, params, "test");
    CHECK(p.values == a.certificate->point.values);
    CHECK(c.evaluate(p).violated());
    const bool quoted = params.find('[') != std::string::npos;  // a[0]=...: a shell pattern
    CHECK(a.certificate->recheck == "stabgeom check " + c.id + " --params " + (quoted ? "'" + params + "'" : params));
    // A reviewer gets something to re-check beyond the claim's own evaluation.
    CHECK_FALSE(a.certificate->evaluation.witnesses.empty());
    ++certificates;
  }
  CHECK(certificates >= 10);  // the check above ran on many refutations, not on none
}

TEST_CASE("the baseline in pieces is the baseline", "[proofs][verify]") {
  // Claims with boundary manifolds, parameters with boundary cases and integer ones: the
  // generator's jump past a piece's first points must land where drawing them would.
  std::vector<const proofs::Claim*> claims;
  for (const auto& c : proofs::catalogue()) {
    bool special = false, integer = false;
    for (const auto& p : c.parameters) special |= !p.special.empty(), integer |= p.integer && p.lo != p.hi;
    if (c.id.rfind("nik22.n5.lemma2", 0) == 0 || c.id.rfind("gk23.radial", 0) == 0 || (special && claims.size() < 6) ||
        (integer && claims.size() < 8))
      claims.push_back(&c);
  }
  REQUIRE(claims.size() >= 4);
  for (const proofs::Claim* c : claims) {
    INFO(c->id);
    const proofs::VerifyOptions o{3, 12};
    const proofs::Verdict whole = proofs::verify_random(*c, o);
    // One point a piece: the first decided point and the refuting one come from later pieces.
    std::vector<proofs::BaselinePiece> pieces;
    for (long k = 0; k < proofs::baseline_points(*c, 12); ++k) pieces.push_back(proofs::baseline_piece(*c, o, k, k + 1));
    const proofs::Verdict joined = proofs::baseline_verdict(*c, o, pieces);
    CHECK(proofs::baseline_refutes(pieces) == std::optional<bool>(whole.verdict == stabgeom::proofs::Outcome::refuted));
    CHECK(joined.verdict == whole.verdict);
    CHECK(joined.strength == whole.strength);
    CHECK(joined.reason == whole.reason);
    CHECK(joined.instances == whole.instances);
    CHECK(joined.decided == whole.decided);
    CHECK(joined.hypothesis_held == whole.hypothesis_held);
    REQUIRE(joined.representative.has_value() == whole.representative.has_value());
    if (whole.representative) CHECK(joined.representative->values == whole.representative->values);
    REQUIRE(joined.certificate.has_value() == whole.certificate.has_value());
    if (whole.certificate) CHECK(joined.certificate->point.values == whole.certificate->point.values);
  }
  // A piece that starts later draws the later points: not those of the first piece.
  const proofs::Claim& c = **std::find_if(claims.begin(), claims.end(),
                                          [](const proofs::Claim* x) { return proofs::baseline_points(*x, 12) == 12; });
  const auto first = proofs::baseline_piece(c, {3, 12}, 0, 1), later = proofs::baseline_piece(c, {3, 12}, 5, 6);
  REQUIRE((first.first_drawn && later.first_drawn));
  CHECK(first.first_drawn->values != later.first_drawn->values);
}

TEST_CASE("the printed Stodola criterion fails on a classic cubic", "[proofs][catalogue]") {
  // s^3 + s^2 + s + 2: all coefficients positive, a1 a2 = 1 < a0 a3 = 2, unstable.
  const auto* c = proofs::find_claim("nik23.stodola");
  REQUIRE(c);
  REQUIRE(c->parts);  // a data claim (nik23_stodola.toml): one instance per degree
  const std::string point = "n=3,a[0]=2,a[1]=1,a[2]=1";
  const auto& cubic = c->parts->instance_for(point);
  const auto e = cubic.evaluate(proofs::parse_point(cubic, point, "test"));
  CHECK(e.violated());
  const auto* fixed = proofs::find_claim("nik23.stodola.corrected");
  REQUIRE(fixed);
  CHECK(fixed->proof.has_value());
}

TEST_CASE("lemma 2 (n = 5) fails in its necessary direction at mu2 = 2", "[proofs][catalogue]") {
  const auto* c = proofs::find_claim("nik22.n5.lemma2.necessary");
  REQUIRE(c);
  // a2 = 2, a3 = 1: the parabola-like curve has no double point, yet mu2 = 2.
  CHECK(c->evaluate(proofs::parse_point(*c, "a2=2,a3=1", "test")).violated());
  CHECK_FALSE(c->evaluate(proofs::parse_point(*c, "a2=1/2,a3=1", "test")).violated());
  // mu2 = 1: the curve retraces itself, a self-intersection; the corrected form holds there.
  const auto* k = proofs::find_claim("nik22.n5.lemma2.corrected");
  REQUIRE(k);
  const auto e = k->evaluate(proofs::parse_point(*k, "a3=77/115,mu2=1", "test"));
  CHECK(e.conclusion == proofs::Truth::yes);
}

TEST_CASE("an empty region with a stable P̂ is empty by a floating grid too", "[proofs][catalogue]") {
  // The instance found by nik23.example3.sufficient (seed 1): P̂ stable, region empty.
  // Independent of the arrangement: the floating Routh test on a 200 x 200 grid over the
  // D-curve's box finds no stable point (a grid can miss a thin region, but this checks
  // that the exact answer is not an artefact of the arrangement).
  const proofs::Coefficients a{Q(0), Q(0), Q("10766596146731/1517056238880"), Q("1799257781/533962884"),
                               Q("1689062112895/231875262528"), Q("17137227/38448488"), Q(1)};
  CHECK(proofs::is_stable(proofs::p_hat(a)));
  const auto r = proofs::plane_region(a, 0, 1, false);
  CHECK(r.topology.empty);
  int stable = 0;
  for (int i = 1; i < 200; ++i)
    for (int j = 1; j < 200; ++j) {
      std::vector<double> c{343.0 * i / 200, 6.4 * j / 200};
      for (std::size_t k = 2; k < a.size(); ++k) c.push_back(stabgeom::to_double(a[k]));
      stable += stabgeom::geom::count_roots_floating(c).is_hurwitz() ? 1 : 0;
    }
  CHECK(stable == 0);
  // ... while the printed inequality of Example 3 holds.
  CHECK(a[2] < a[3] / a[5] * (a[4] - 3 * a[3] * a[6] / (4 * a[5])));
}

TEST_CASE("bad parameters are errors naming the parameter", "[proofs][errors]") {
  const auto* c = proofs::find_claim("nik22.n5.lemma2.necessary");
  REQUIRE(c);
  CHECK_THROWS_WITH(proofs::parse_point(*c, "a2=2", "--params"),
                    "--params: the parameter is missing (read \"a3\"; expected a value in [1/16, 16]) [bad-params]");
  CHECK_THROWS_WITH(proofs::parse_point(*c, "a2=2,a3=100", "--params"),
                    "--params a3: outside the claim's parameter space (read \"100\"; expected a value in [1/16, 16]) "
                    "[bad-params]");
  CHECK_THROWS_WITH(proofs::parse_point(*c, "a2=2,a3=1,b=1", "--params"),
                    "--params: no such parameter in nik22.n5.lemma2.necessary (read \"b\"; expected one of a2, a3, a4, "
                    "a5) [bad-params]");
  CHECK_THROWS_WITH(proofs::parse_point(*c, "a2=2,a2=1", "--params"),
                    "--params: the parameter is given twice (read \"a2\"; expected each parameter once) [bad-params]");
  CHECK_THROWS_WITH(proofs::parse_point(*c, "a2", "--params"),
                    "--params: not a name=value pair (read \"a2\"; expected name=value,... such as a2=60,a3=54) "
                    "[bad-params]");
}

TEST_CASE("boundary projections land exactly on their manifolds", "[proofs][catalogue]") {
  // Draw many points of each claim with boundaries and project them: every projection that
  // exists stays in the space and satisfies the manifold's equation exactly.
  auto mu2 = [](const proofs::Point& p) { return Q(p[0] * p[3] / (p[1] * p[2])); };
  auto mu3 = [](const proofs::Point& p) { return Q(p[1] * p[4] / (p[2] * p[3])); };
  int projected = 0;
  for (const auto& c : proofs::catalogue()) {
    if (c.boundaries.empty()) continue;
    INFO(c.id);
    for (int k = 1; k <= 40; ++k) {
      proofs::Point p;
      for (const auto& par : c.parameters)
        p.values.push_back(par.integer ? par.lo : par.lo + (par.hi - par.lo) * fraction(k, 41));
      for (const auto& b : c.boundaries) {
        const auto q = b.project(p);
        if (!q) continue;
        ++projected;
        INFO(b.name);
        for (std::size_t i = 0; i < q->values.size(); ++i) {
          CHECK(c.parameters[i].lo <= (*q)[i]);
          CHECK((*q)[i] <= c.parameters[i].hi);
        }
        CHECK_NOTHROW(c.evaluate(*q));
        if (b.name == "mu2 = 1") CHECK(mu2(*q) == 1);
        if (b.name == "mu2 + mu3 = 1") CHECK(mu2(*q) + mu3(*q) == 1);
        if (b.name == "4 mu2 + 3 mu3 = 4") CHECK(4 * mu2(*q) + 3 * mu3(*q) == 4);
      }
    }
  }
  CHECK(projected > 100);
}

TEST_CASE("margins are finite and point at the counterexamples", "[proofs][catalogue][search]") {
  // At each certificate ever found, a claim's margin is not clearly negative: it is the
  // search's guide to those violations (boundary cases sit at 0).
  std::ifstream in(STABGEOM_REGRESSION_FILE);
  REQUIRE(in.good());
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    const auto space = line.find(' ');
    const auto* c = proofs::find_claim(line.substr(0, space));
    REQUIRE(c);
    if (c->parts) c = &c->parts->instance_for(line.substr(space + 1));  // a data claim: the point's instance
    if (!c->margin) continue;
    INFO(line);
    const proofs::Point p = proofs::parse_point(*c, line.substr(space + 1), "regression");
    std::vector<double> v;
    for (const Q& x : p.values) v.push_back(stabgeom::to_double(x));
    const double m = c->margin(v);
    CHECK(std::isfinite(m));
    CHECK(m > -1e-6);
  }
}

TEST_CASE("every counterexample ever found is still a counterexample", "[proofs][regression]") {
  std::ifstream in(STABGEOM_REGRESSION_FILE);
  REQUIRE(in.good());
  int replayed = 0;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    const auto space = line.find(' ');
    REQUIRE(space != std::string::npos);
    const std::string id = line.substr(0, space), params = line.substr(space + 1);
    INFO(line);
    const auto* c = proofs::find_claim(id);
    REQUIRE(c);
    if (c->parts) c = &c->parts->instance_for(params);  // a data claim: the point's instance
    CHECK(c->evaluate(proofs::parse_point(*c, params, "regression")).violated());
    ++replayed;
  }
  CHECK(replayed >= 1);
}
