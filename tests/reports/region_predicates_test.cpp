// One meaning for region predicates: the claim language's region_empty, region_bounded,
// region_convex and region_components say what `stabgeom region --json` says, on random
// planes and root regions, empty ones included (the table in docs/claim-language.md).
#include <catch2/catch.hpp>

#include <random>
#include <string>
#include <vector>

#include "geom/gamma.hpp"
#include "geom/region_summary.hpp"
#include "proofs/claim_file.hpp"
#include "reports/region_report.hpp"
#include "tests/support/seed.hpp"

namespace proofs = stabgeom::proofs;
namespace geom = stabgeom::geom;
using stabgeom::Q;

namespace {

struct Plane {
  std::vector<int> coefficients;  // ascending; the entries at i and j are placeholders
  int i = 0, j = 1;
  std::string gamma_spec, gamma_call;  // "shift:1/2" and "shift(1/2)"
};

// The truth of one predicate of the claim language on the plane.
proofs::Truth predicate(const Plane& p, const std::string& term) {
  std::string coefficients;
  for (std::size_t k = 0; k < p.coefficients.size(); ++k)
    coefficients += (k ? ", " : "") + std::to_string(p.coefficients[k]);
  const std::string text = "id = \"t.region\"\nstatement = \"s\"\n[parameters]\nd = [\"0\", \"1\"]\n[polynomial]\n"
                           "coefficients = [" + coefficients + "]\n[plane]\naxes = [" + std::to_string(p.i) + ", " +
                           std::to_string(p.j) + "]\n[claim]\nconclusion = \"" + term + "\"\n";
  const auto f = proofs::load_claim_text(text, "t.toml");
  return f.claim.evaluate(proofs::parse_point(f.claim, "d=1/2", "t")).conclusion;
}

bool as_bool(proofs::Truth t) {
  REQUIRE(t != proofs::Truth::unknown);
  return t == proofs::Truth::yes;
}

}  // namespace

TEST_CASE("region predicates agree with region --json on random planes, empty ones too", "[reports][region]") {
  std::mt19937_64 rng(stabgeom::test::seed());
  const std::vector<std::pair<std::string, std::string>> gammas = {
      {"hurwitz", "hurwitz()"}, {"shift:1/2", "shift(1/2)"}, {"shift:-1/2", "shift(-1/2)"},
      {"sector:1", "sector(1)"}, {"disc:-1,1", "disc(-1, 1)"}};
  // One region of each kind for certain (empty: s^4 + s^3 + s^2 + a1 s + a0 shifted by 1;
  // unbounded: the quadratics' quadrant; bounded: n = 4 with a2 = 2, a3 = 3), then random ones.
  std::vector<Plane> planes = {{{0, 0, 1, 1, 1}, 0, 1, "shift:1", "shift(1)"},
                               {{0, 0, 1}, 0, 1, "hurwitz", "hurwitz()"},
                               {{0, 0, 2, 3, 1}, 0, 1, "hurwitz", "hurwitz()"}};
  for (int trial = 0; trial < 11; ++trial) {
    Plane p;
    const int n = 2 + static_cast<int>(rng() % 3);
    p.coefficients.resize(n + 1);
    for (int k = 0; k < n; ++k) p.coefficients[k] = static_cast<int>(rng() % 7) - 3;
    p.coefficients[n] = 1 + static_cast<int>(rng() % 2);
    p.i = static_cast<int>(rng() % (n - 1));  // the plane keeps the leading coefficient fixed
    p.j = p.i + 1 + static_cast<int>(rng() % (n - 1 - p.i));
    std::tie(p.gamma_spec, p.gamma_call) = gammas[rng() % gammas.size()];
    planes.push_back(p);
  }
  int empty = 0, unbounded = 0, bounded_nonempty = 0;
  for (const Plane& p : planes) {
    CAPTURE(p.coefficients, p.i, p.j, p.gamma_spec);

    std::vector<Q> a(p.coefficients.begin(), p.coefficients.end());
    geom::Section s = geom::Section::coefficient_plane(a, p.i, p.j);
    s.gamma = geom::parse_gamma(p.gamma_spec, "test");
    geom::SummaryOptions so;
    so.grid = 16;
    const auto j = stabgeom::reports::region_json(s, geom::summarise_region(s, so), 1);

    const std::string g = "(P, " + p.gamma_call + ")";
    CHECK(as_bool(predicate(p, "region_empty" + g)) == j["empty"].get<bool>());
    CHECK(as_bool(predicate(p, "region_bounded" + g)) == j["bounded"].get<bool>());
    CHECK(j["bounded"].get<bool>() == !j["unbounded"].get<bool>());
    CHECK(as_bool(predicate(p, "region_components" + g + " == " + std::to_string(j["components"].get<int>()))));
    // Convexity: the exact test decides both; region --json may add a certificate of
    // non-convexity where that test is undecided, and the claim language then says unknown.
    const proofs::Truth convex = predicate(p, "region_convex" + g);
    if (convex != proofs::Truth::unknown) CHECK(j["convex"] == (convex == proofs::Truth::yes));
    else CHECK((j["convex"].is_null() || j["convex"] == false));
    if (j["empty"].get<bool>()) {
      ++empty;
      CHECK(j["convex"] == true);
      CHECK(convex == proofs::Truth::yes);
      CHECK(j["bounded"] == true);
    } else if (j["unbounded"].get<bool>()) {
      ++unbounded;
    } else {
      ++bounded_nonempty;
    }
  }
  // The fixed planes cover the three kinds of region.
  CHECK(empty > 0);
  CHECK(unbounded > 0);
  CHECK(bounded_nonempty > 0);
}
