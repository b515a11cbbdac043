#include <catch2/catch.hpp>

#include "geom/error.hpp"
#include "geom/region.hpp"

using stabgeom::Q;
using stabgeom::geom::Polynomial;
using stabgeom::geom::Section;
namespace geom = stabgeom::geom;

namespace {
Section plane(std::vector<Q> c, int i, int j) { return Section::coefficient_plane(c, i, j); }
Section section(std::vector<Q> p0, std::vector<Q> p1, std::vector<Q> p2) {
  Section s;
  s.p0 = Polynomial(std::move(p0));
  s.p1 = Polynomial(std::move(p1));
  s.p2 = Polynomial(std::move(p2));
  return s;
}
}  // namespace

TEST_CASE("the n = 3 region in (a0, a1) is one unbounded component", "[geom][region]") {
  // 0 < a0 < a1 a2 / a3 with a2 = 2, a3 = 1: a wedge in the first quadrant.
  const Section s = plane({Q(0), Q(0), Q(2), Q(1)}, 0, 1);
  const auto dd = geom::decompose(s);
  REQUIRE(dd.has_curve());
  // D-curve a0 = a2 x, a1 = a3 x: every point satisfies a0 a3 = a1 a2 exactly.
  for (int k = 1; k <= 20; ++k) {
    const auto p = dd.curve_point(stabgeom::fraction(k, 3));
    REQUIRE(p);
    CHECK(p->first * 1 == p->second * 2);
  }
  const auto t = geom::region_topology(s);
  CHECK_FALSE(t.empty);
  CHECK(t.components == 1);
  CHECK(t.unbounded);
  const auto& w = t.component_witnesses.at(0);
  CHECK(sgn(w.first) > 0);
  CHECK(w.first < 2 * w.second);
}

TEST_CASE("the n = 4 region in (a0, a1) is one bounded component", "[geom][region]") {
  // a1 a2 a3 > a0 a3^2 + a1^2 a4, a0 > 0: with a2 = a3 = a4 = 1, 0 < a0 < a1 - a1^2.
  const Section s = plane({Q(0), Q(0), Q(1), Q(1), Q(1)}, 0, 1);
  const auto dd = geom::decompose(s);
  for (int k = 1; k <= 20; ++k) {
    const auto p = dd.curve_point(stabgeom::fraction(k, 7));  // a0 = x - x^2, a1 = x: on a1 a2 a3 = a0 a3^2 + a1^2 a4
    REQUIRE(p);
    CHECK(p->second == p->first + p->second * p->second);
  }
  const auto t = geom::region_topology(s);
  CHECK(t.components == 1);
  CHECK_FALSE(t.unbounded);
  const auto& w = t.component_witnesses.at(0);
  CHECK(sgn(w.first) > 0);
  CHECK(w.first < w.second - w.second * w.second);
}

TEST_CASE("a region that must be empty has no stable face", "[geom][region]") {
  // a0 + a1 s + 0 s^2 + s^3: a zero coefficient, never Hurwitz.
  const auto t = geom::region_topology(plane({Q(0), Q(0), Q(0), Q(1)}, 0, 1));
  CHECK(t.empty);
  CHECK(t.components == 0);
  CHECK(t.faces >= 1);
}

TEST_CASE("a section through the singular line has two components", "[geom][region]") {
  // P = k1 + k2 s + k1 s^2: degree 2, Hurwitz iff all coefficients have one strict sign,
  // i.e. k1 k2 > 0: the open first and third quadrants.
  const Section s = section({}, {Q(1), Q(0), Q(1)}, {Q(0), Q(1)});
  const auto t = geom::region_topology(s);
  CHECK(t.components == 2);
  CHECK(t.unbounded);
  for (const auto& w : t.component_witnesses) CHECK(sgn(w.first) * sgn(w.second) > 0);
}

TEST_CASE("a same-parity plane is bounded by lines", "[geom][region]") {
  // n = 3, (a0, a2) with a1 = a3 = 1: stable iff a2 > a0 > 0. No D-curve: d = 0; the
  // singular frequency x = 1 gives the line a0 = a2.
  const Section s = plane({Q(0), Q(1), Q(0), Q(1)}, 0, 2);
  const auto dd = geom::decompose(s);
  CHECK_FALSE(dd.has_curve());
  REQUIRE(dd.singular.size() == 1);
  const auto t = geom::region_topology(s);
  CHECK(t.components == 1);
  CHECK(t.unbounded);
  const auto& w = t.component_witnesses.at(0);
  CHECK(sgn(w.first) > 0);
  CHECK(w.first < w.second);
}

TEST_CASE("bad planes and degenerate sections are errors", "[geom][region][errors]") {
  CHECK_THROWS_WITH(plane({Q(1), Q(1), Q(1)}, 1, 1), Catch::Contains("[bad-plane]"));
  CHECK_THROWS_WITH(plane({Q(1), Q(1), Q(1)}, 0, 3), Catch::Contains("[bad-plane]"));
  CHECK_THROWS_WITH(geom::decompose(section({Q(1)}, {Q(1), Q(1)}, {Q(2), Q(2)})),
                    Catch::Contains("linearly dependent"));
}
