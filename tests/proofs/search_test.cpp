// The NLopt search, its certification and the shrinking of certificates.
#include <catch2/catch.hpp>

#include <cmath>

#include "geom/error.hpp"
#include "proofs/certify.hpp"
#include "proofs/search.hpp"

namespace proofs = stabgeom::proofs;
using stabgeom::fraction;
using stabgeom::Q;

namespace {

// A claim violated only in a narrow window of (x, y): |x - 0.7316| < 1e-4 and y > 0.9,
// decided exactly on rationals; its margin leads there. Random points almost never land
// in it; the search should.
proofs::Claim needle() {
  proofs::Claim c;
  c.id = "test.needle";
  c.source = "test";
  c.statement = "no point of the window";
  c.reading = "synthetic";
  c.parameters = {{"x", Q(0), Q(1), true}, {"y", Q(0), Q(1), true}};
  c.normalisation = "none";
  c.evaluate = [](const proofs::Point& p) {
    proofs::Evaluation e;
    const Q d = abs(Q(p[0] - fraction(7316, 10000)));
    e.conclusion = d < fraction(1, 10000) && p[1] > fraction(9, 10) ? proofs::Truth::no : proofs::Truth::yes;
    e.detail = "x = " + stabgeom::to_string(p[0]);
    return e;
  };
  c.margin = [](const std::vector<double>& v) {
    return std::min(1e-4 - std::fabs(v[0] - 0.7316), v[1] - 0.9);
  };
  return c;
}

}  // namespace

TEST_CASE("the search finds a narrow counterexample that random points miss", "[proofs][search]") {
  const proofs::Claim c = needle();
  const auto random = proofs::verify_random(c, {1, 20});
  CHECK(random.verdict == stabgeom::proofs::Outcome::confirmed);  // 20 random points miss a 2e-4 x 0.1 window
  const auto found = proofs::verify_search(c, {1, 20, 1});
  INFO(found.reason);
  REQUIRE(found.verdict == stabgeom::proofs::Outcome::refuted);
  CHECK(found.method == proofs::Method::search);
  REQUIRE(found.certificate);
  REQUIRE(found.found);
  CHECK(c.evaluate(found.certificate->point).violated());
  CHECK(c.evaluate(found.found->point).violated());
  // Shrunk: no larger denominators than found.
  for (std::size_t i = 0; i < 2; ++i)
    CHECK(found.certificate->point[i].get_den() <= found.found->point[i].get_den());
}

TEST_CASE("the search gives the same verdict with one thread and with two", "[proofs][search]") {
  const proofs::Claim c = needle();
  const auto one = proofs::verify_search(c, {5, 20, 1});
  const auto two = proofs::verify_search(c, {5, 20, 2});
  CHECK(one.verdict == two.verdict);
  CHECK(one.evaluations == two.evaluations);
  CHECK(one.evaluations_to_certificate == two.evaluations_to_certificate);
  REQUIRE(one.certificate.has_value() == two.certificate.has_value());
  if (one.certificate) CHECK(one.certificate->point.values == two.certificate->point.values);
}

TEST_CASE("the search alone reports the evaluations it needed", "[proofs][search]") {
  const proofs::Claim c = needle();
  proofs::SearchOptions o;
  o.seed = 1, o.budget = 20, o.threads = 1, o.baseline = false;
  const auto v = proofs::verify_search(c, o);
  REQUIRE(v.verdict == stabgeom::proofs::Outcome::refuted);
  CHECK(v.instances == 0);  // no exact random baseline
  CHECK(v.evaluations_to_certificate > 0);
  CHECK(v.evaluations_to_certificate <= v.evaluations);
}

namespace {
Q on_parabola(const Q& x) { return Q(x * x / 3 + fraction(1, 7919)); }
}  // namespace

TEST_CASE("a violation that lives on a boundary manifold is found through it", "[proofs][search]") {
  // Violated only on the parabola y = x^2 / 3 + 1/7919 (measure zero): no random point and no rounded
  // floating optimum lands on it exactly, but the projection onto it of any point does (its exact points have large denominators,
  // which the short rationals of samplers and certification never have).
  proofs::Claim c;
  c.id = "test.diagonal";
  c.source = c.statement = c.reading = c.normalisation = "test";
  c.parameters = {{"x", Q(0), Q(1), true}, {"y", Q(0), Q(1), true}};
  c.evaluate = [](const proofs::Point& p) {
    proofs::Evaluation e;
    e.conclusion = p[1] == on_parabola(p[0]) && p[0] > fraction(1, 2) ? proofs::Truth::no : proofs::Truth::yes;
    return e;
  };
  c.margin = [](const std::vector<double>& v) { return std::min(1e-9 - std::fabs(v[1] - v[0] * v[0] / 3 - 1.0 / 7919), v[0] - 0.5); };
  CHECK(proofs::verify_search(c, {1, 50, 1}).verdict == stabgeom::proofs::Outcome::confirmed);
  c.boundaries.push_back({"y = x^2 / 3 + 1/7919", [](const proofs::Point& p) {
                            proofs::Point q = p;
                            q.values[1] = on_parabola(q.values[0]);
                            return std::optional<proofs::Point>(q);
                          }});
  const auto v = proofs::verify_random(c, {1, 50});
  REQUIRE(v.verdict == stabgeom::proofs::Outcome::refuted);  // a quarter of the draws sit on the parabola
  CHECK(v.certificate->point[1] == on_parabola(v.certificate->point[0]));
  // The search alone reaches it too: its candidates are projected before the exact check.
  proofs::SearchOptions o;
  o.seed = 1, o.budget = 50, o.threads = 1, o.baseline = false;
  CHECK(proofs::verify_search(c, o).verdict == stabgeom::proofs::Outcome::refuted);
}

TEST_CASE("an interrupted search says so and keeps no false certificate", "[proofs][search]") {
  proofs::Claim c = needle();
  // A claim that is never violated: the interrupt leaves it inconclusive.
  c.evaluate = [](const proofs::Point&) {
    proofs::Evaluation e;
    e.conclusion = proofs::Truth::yes;
    return e;
  };
  std::atomic<bool> stop{true};
  const auto v = proofs::verify_search(c, {1, 20, 1, 0, &stop});
  CHECK(v.verdict == stabgeom::proofs::Outcome::inconclusive);
  CHECK(v.interrupted);
  CHECK_FALSE(v.certificate);
}

TEST_CASE("shrinking keeps the violation and simplifies each coordinate", "[proofs][search]") {
  const proofs::Claim c = needle();
  const proofs::Point p{{Q("7316123/10000000"), Q("987654321/1000000000")}};
  REQUIRE(c.evaluate(p).violated());
  const proofs::Point s = proofs::shrink(c, p);
  CHECK(c.evaluate(s).violated());
  CHECK(s[1] == 1);  // the simplest y > 9/10 in [0, 1]
  CHECK(s[0].get_den() < p[0].get_den());
  // rationalise rounds to the simplest rational within 2^-12 relative, inside the range.
  const proofs::Point r = proofs::rationalise(c, {0.5000001, 1.7});
  CHECK(r[0] == fraction(1, 2));
  CHECK(r[1] == 1);
}

TEST_CASE("shrinking passes a broken invariant on instead of reading it as not violated", "[proofs][search]") {
  proofs::Claim c = needle();
  const proofs::Point p{{Q("7316123/10000000"), Q("987654321/1000000000")}};
  const auto inner = c.evaluate;
  c.evaluate = [inner, p](const proofs::Point& q) {
    if (q.values != p.values) STABGEOM_CHECK(false, "an injected broken invariant");
    return inner(q);
  };
  CHECK_THROWS_AS(proofs::shrink(c, p), stabgeom::InternalError);
  // A user-facing error at a candidate (a degenerate point) is only no simpler counterexample.
  c.evaluate = [inner, p](const proofs::Point& q) {
    if (q.values != p.values) stabgeom::fail("degenerate-polynomial", "test", "", "injected", "");
    return inner(q);
  };
  CHECK(proofs::shrink(c, p).values == p.values);
}
