// Exact convexity, the polygonal region and the location of curve points.
#include <catch2/catch.hpp>

#include <random>

#include "geom/curve.hpp"
#include "geom/region.hpp"
#include "geom/region_geometry.hpp"
#include "tests/support/seed.hpp"

using stabgeom::fraction;
using stabgeom::Q;
using stabgeom::geom::PointQ;
using stabgeom::geom::Polynomial;
using stabgeom::geom::Section;
namespace geom = stabgeom::geom;

namespace {

Section coefficient_plane_of(std::vector<Q> c, int i, int j) { return Section::coefficient_plane(c, i, j); }

struct Analysed {
  Section section;
  geom::DDecomposition dd;
  geom::RegionTopology topology;
  geom::BoundaryStructure boundary;
  geom::ConvexityVerdict convexity;
};

Analysed analyse(const Section& s) {
  const geom::ExactRegion r(s);
  Analysed a{s, r.decomposition(), r.topology(), r.boundary(), {}};
  a.convexity = geom::decide_convexity(s, a.dd, a.topology, a.boundary);
  return a;
}

void check_certificate(const Section& s, const geom::NonConvexity& c) {
  CHECK(s.is_stable_at(c.p.first, c.p.second));
  CHECK(s.is_stable_at(c.q.first, c.q.second));
  CHECK_FALSE(s.is_stable_at(c.between.first, c.between.second));
  CHECK(c.between.first == c.p.first + c.t * (c.q.first - c.p.first));
  CHECK(c.between.second == c.p.second + c.t * (c.q.second - c.p.second));
}

}  // namespace

TEST_CASE("the n = 4 region is convex, exactly, and its polygon is inscribed", "[geom][region][convexity]") {
  // a1 = a3 x, a0 = a2 x - a4 x^2 with a2 = 11, a3 = 6, a4 = 1: a parabolic segment of
  // area a3 a2^3 / (6 a4^2) = 1331 (the integral of a0 da1 over x in (0, a2 / a4)).
  const Analysed a = analyse(coefficient_plane_of({Q(0), Q(0), Q(11), Q(6), Q(1)}, 0, 1));
  CHECK(a.convexity.convex == stabgeom::Truth::yes);
  CHECK(a.convexity.strength == "exact");
  CHECK(a.convexity.undecided_corners == 0);
  const auto polys = geom::polygonal_region(a.dd, a.boundary, {4000});
  REQUIRE(polys.size() == 1);
  REQUIRE(polys[0]);
  REQUIRE(polys[0]->area);
  // Vertices on the boundary of a convex set: the polygon lies inside it.
  CHECK(*polys[0]->area < 1331);
  CHECK(*polys[0]->area > Q(1331) * Q(fraction(9999, 10000)));
  CHECK(polys[0]->on_boundary);
  std::size_t n = 0;
  for (const auto& loop : polys[0]->loops)
    for (const PointQ& v : loop) {
      ++n;
      // On the closed-form boundary: a0 = 0, or a1 a2 a3 = a0 a3^2 + a1^2 a4.
      const Q& a0 = v.first;
      const Q& a1 = v.second;
      CHECK((sgn(a0) == 0 || a1 * 11 * 6 == a0 * 36 + a1 * a1));
    }
  CHECK(n > 3000);
}

TEST_CASE("the n = 3 wedge is convex and unbounded: no polygon", "[geom][region][convexity]") {
  const Analysed a = analyse(coefficient_plane_of({Q(0), Q(0), Q(2), Q(1)}, 0, 1));
  CHECK(a.convexity.convex == stabgeom::Truth::yes);
  const auto polys = geom::polygonal_region(a.dd, a.boundary, {});
  REQUIRE(polys.size() == 1);
  CHECK_FALSE(polys[0]);
}

TEST_CASE("a section by a1 = a2 a3 / (4 a4) is not convex, with a certificate", "[geom][region][convexity]") {
  // n = 5, a3 = 2, a4 = 1, a5 = 1/2: P = a0 + a1 (s + 2 s^2) + 2 s^3 + s^4 + s^5 / 2.
  Section s;
  s.p0 = Polynomial({Q(0), Q(0), Q(0), Q(2), Q(1), fraction(1, 2)});
  s.p1 = Polynomial({Q(1)});
  s.p2 = Polynomial({Q(0), Q(1), Q(2)});
  const Analysed a = analyse(s);
  REQUIRE(a.topology.components == 1);
  CHECK(a.convexity.convex == stabgeom::Truth::no);
  REQUIRE(a.convexity.certificate);
  check_certificate(s, *a.convexity.certificate);
}

TEST_CASE("two components are not convex; an empty region is", "[geom][region][convexity]") {
  Section two;
  two.p1 = Polynomial({Q(1), Q(0), Q(1)});
  two.p2 = Polynomial({Q(0), Q(1)});
  const Analysed a = analyse(two);
  CHECK(a.convexity.convex == stabgeom::Truth::no);
  const Analysed e = analyse(coefficient_plane_of({Q(0), Q(0), Q(0), Q(1)}, 0, 1));
  CHECK(e.convexity.convex == stabgeom::Truth::yes);
}

TEST_CASE("exact convexity agrees with a random segment search", "[geom][region][convexity][random]") {
  // Random (a0, a1) planes and sections: an exact "convex" must survive many random
  // segments between stable points, and an exact "not convex" must come with a valid
  // certificate whenever one is constructed.
  std::mt19937_64 rng(stabgeom::test::seed() + 31);
  auto positive = [&] { return fraction(std::uniform_int_distribution<long>(1, 64)(rng), 8); };
  int decided = 0, convex = 0;
  for (int round = 0; round < 24; ++round) {
    const int n = 4 + round % 4;
    std::vector<Q> c(static_cast<std::size_t>(n) + 1);
    for (auto& q : c) q = positive();
    Section s = coefficient_plane_of(c, 0, 1);
    if (round % 3 == 2) s.p2 = s.p2 + Polynomial({Q(0), Q(0), positive()});  // a2 tied to a1
    const Analysed a = analyse(s);
    INFO("round " << round << ", reason: " << a.convexity.reason);
    if (!is_decided(a.convexity.convex)) continue;
    ++decided;
    if (a.convexity.convex == stabgeom::Truth::no) {
      if (a.convexity.certificate) check_certificate(s, *a.convexity.certificate);
      continue;
    }
    ++convex;
    if (a.topology.empty || a.topology.unbounded) continue;
    // Stable points by rejection in a box around the witness and the polygon.
    const auto polys = geom::polygonal_region(a.dd, a.boundary, {400});
    REQUIRE(polys.at(0));
    Q x0 = polys[0]->loops[0][0].first, x1 = x0, y0 = polys[0]->loops[0][0].second, y1 = y0;
    for (const auto& v : polys[0]->loops[0])
      x0 = std::min(x0, v.first), x1 = std::max(x1, v.first), y0 = std::min(y0, v.second), y1 = std::max(y1, v.second);
    std::vector<PointQ> stable;
    for (int k = 0; k < 400 && stable.size() < 60; ++k) {
      const PointQ p{x0 + (x1 - x0) * fraction(std::uniform_int_distribution<long>(0, 1024)(rng), 1024),
                     y0 + (y1 - y0) * fraction(std::uniform_int_distribution<long>(0, 1024)(rng), 1024)};
      if (s.is_stable_at(p.first, p.second)) stable.push_back(p);
    }
    for (std::size_t i = 0; i + 1 < stable.size(); ++i)
      for (int k = 1; k < 8; ++k) {
        const Q t = fraction(k, 8);
        const PointQ m{stable[i].first + t * (stable[i + 1].first - stable[i].first),
                       stable[i].second + t * (stable[i + 1].second - stable[i].second)};
        CHECK(s.is_stable_at(m.first, m.second));
      }
  }
  CHECK(decided >= 12);  // the exact analysis decides most of these
  CHECK(convex >= 1);
}

TEST_CASE("polygon vertices are unstable boundary points", "[geom][region][polygon]") {
  const Analysed a = analyse(coefficient_plane_of({Q(0), Q(0), Q(60), Q(54), Q(20), Q(3), fraction(1, 10)}, 0, 1));
  const auto polys = geom::polygonal_region(a.dd, a.boundary, {500});
  REQUIRE(polys.at(0));
  for (const auto& v : polys[0]->loops.at(0)) CHECK_FALSE(a.section.is_stable_at(v.first, v.second));
  REQUIRE(polys[0]->area);
  CHECK(sgn(*polys[0]->area) > 0);  // counter-clockwise
}

TEST_CASE("special points of the D-curve are located on the boundary or outside", "[geom][region][location]") {
  // n = 5, a2 = a3 = 10, a4 = 5, a5 = 1: a0 = 10 x - 5 x^2, a1 = 10 x - x^2. The region is
  // bounded by the arc x in (0, 2) and the a1 axis; the vertical tangent (x = 1) is on that
  // arc, the horizontal one (x = 5) beyond it.
  const Section s = coefficient_plane_of({Q(0), Q(0), Q(10), Q(10), Q(5), Q(1)}, 0, 1);
  const Analysed a = analyse(s);
  const auto c = geom::analyse_curve(geom::as_parametric(a.dd));
  REQUIRE(c.vertical_tangents.size() == 1);
  REQUIRE(c.horizontal_tangents.size() == 1);
  CHECK(geom::locate_on_curve(a.boundary, c.vertical_tangents[0].t) == "boundary");
  CHECK(geom::locate_on_curve(a.boundary, c.horizontal_tangents[0].t) == "outside");
  // A rational parameter on the far part of the curve.
  CHECK(geom::locate_on_curve(a.boundary, {Polynomial({Q(-7), Q(1)}), Q(7), Q(7)}) == "outside");
  CHECK(geom::locate_on_curve(a.boundary, {Polynomial({Q(-1), Q(2)}), fraction(1, 2), fraction(1, 2)}) == "boundary");
}
