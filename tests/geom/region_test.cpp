#include <catch2/catch.hpp>

#include "geom/error.hpp"
#include <random>

#include "geom/region.hpp"
#include "tests/support/seed.hpp"

using stabgeom::fraction;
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

// The box from horizontal strips against the one from the swapped arrangement: the same
// algebraic numbers have the same enclosures (dyadic cells, functions of the numbers
// alone) and the same correctly rounded doubles; the boundary points may differ where an
// extreme is attained along a segment, but lie inside the k1 box. The k1 extremes are
// computed the same way in both, after different queries.
void check_same_box(const geom::ExactBox& strips, const geom::ExactBox& swapped) {
  auto same = [&](const geom::ExtremeValue& a, const geom::ExtremeValue& b) {
    CHECK(a.lo == b.lo);
    CHECK(a.hi == b.hi);
    CHECK(a.at_k2 == b.at_k2);
    CHECK(a.at_k1 >= strips.k1_inf.value - 1e-9);
    CHECK(a.at_k1 <= strips.k1_sup.value + 1e-9);
  };
  same(strips.k2_inf, swapped.k2_inf);
  same(strips.k2_sup, swapped.k2_sup);
  CHECK(strips.k2_inf.lo < strips.k2_sup.hi);
  CHECK(strips.k1_inf.lo == swapped.k1_inf.lo);
  CHECK(strips.k1_sup.hi == swapped.k1_sup.hi);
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

TEST_CASE("exact membership agrees with the stability test on 10^4 random points per instance",
          "[geom][region][random]") {
  std::mt19937_64 rng(stabgeom::test::seed() + 10);
  auto coord = [&](int span) {
    return stabgeom::fraction(std::uniform_int_distribution<long>(-span * 256, span * 256)(rng), 256);
  };
  struct Instance {
    const char* name;
    Section s;
    int span;
  };
  const std::vector<Instance> instances{
      {"n=3 (a0,a1)", plane({Q(0), Q(0), Q(2), Q(1)}, 0, 1), 3},
      {"n=4 (a0,a1)", plane({Q(0), Q(0), Q(1), Q(1), Q(1)}, 0, 1), 1},
      {"n=6 (a0,a1)", plane({Q(0), Q(0), Q(60), Q(54), Q(28), Q(8), Q(1)}, 0, 1), 80},
      {"n=5 (a1,a2)", plane({Q(1), Q(0), Q(0), Q(4), Q(3), Q(1)}, 1, 2), 6},
      {"k1 + k2 s + k1 s^2", section({}, {Q(1), Q(0), Q(1)}, {Q(0), Q(1)}), 2},
      {"n=3 (a0,a2)", plane({Q(0), Q(1), Q(0), Q(1)}, 0, 2), 3},
  };
  for (const auto& inst : instances) {
    INFO(inst.name);
    const geom::ExactRegion region(inst.s);
    std::vector<stabgeom::geom::PointQ> pts;
    for (int i = 0; i < stabgeom::test::scaled(10000, 500); ++i) pts.push_back({coord(inst.span), coord(inst.span)});
    const std::vector<bool> inside = region.contains(pts);
    const geom::StabilityProbe probe(inst.s);
    const geom::AffineHurwitzFilter filter(inst.s.p0, inst.s.p1, inst.s.p2);
    int stable = 0, disagreements = 0, filtered = 0;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const bool exact = inst.s.is_stable_at(pts[i].first, pts[i].second);
      const std::optional<bool> fast = decided(filter.is_hurwitz_at(pts[i].first, pts[i].second));
      stable += exact;
      filtered += fast.has_value();
      if (exact != inside[i] || exact != probe.is_stable_at(pts[i].first, pts[i].second) ||
          (fast && *fast != exact)) {
        ++disagreements;
        UNSCOPED_INFO("point " << pts[i].first << ", " << pts[i].second << ": stable " << exact);
      }
    }
    CHECK(disagreements == 0);
    CHECK(stable > 0);  // the box is not all outside: the check means something
    CHECK(filtered * 10 >= static_cast<int>(pts.size()) * 9);  // the filter decides most points
  }
}

TEST_CASE("vertical slabs and CGAL's sweep locate points in the same faces", "[geom][region][random]") {
  // contains() locates by vertical slabs and leaves points on critical verticals to the
  // sweep; contains_by_sweep() locates every point by the sweep. Coordinates on a coarse
  // grid put many points on the critical verticals (k1 = 0 is a vertex's abscissa or a
  // vertical line in most of these), on the curves and on their crossings.
  std::mt19937_64 rng(stabgeom::test::seed() + 11);
  auto along = [](Section s, geom::Gamma g) {
    s.gamma = std::move(g);
    return s;
  };
  struct Instance {
    const char* name;
    Section s;
    int span;
  };
  const std::vector<Instance> instances{
      {"n=4 (a0,a1)", plane({Q(0), Q(0), Q(1), Q(1), Q(1)}, 0, 1), 1},
      {"n=6 (a0,a1)", plane({Q(0), Q(0), Q(60), Q(54), Q(28), Q(8), Q(1)}, 0, 1), 80},
      {"n=5 (a1,a2)", plane({Q(1), Q(0), Q(0), Q(4), Q(3), Q(1)}, 1, 2), 6},
      {"k1 + k2 s + k1 s^2", section({}, {Q(1), Q(0), Q(1)}, {Q(0), Q(1)}), 2},
      {"n=3 (a0,a2)", plane({Q(0), Q(1), Q(0), Q(1)}, 0, 2), 3},
      {"sector n=3 (a0,a1)", along(plane({Q(0), Q(0), Q(3), Q(1)}, 0, 1), geom::Gamma::sector(Q(2))), 4},
      {"Schur (a1,a2)", along(plane({fraction(1, 4), Q(0), Q(0)}, 1, 2), geom::Gamma::disc(Q(0), Q(1))), 3},
  };
  for (const auto& inst : instances) {
    INFO(inst.name);
    const geom::ExactRegion region(inst.s);
    std::vector<stabgeom::geom::PointQ> pts;
    for (const int den : {4, 256}) {
      std::uniform_int_distribution<long> c(-inst.span * den, inst.span * den);
      for (int i = 0; i < stabgeom::test::scaled(1000, 100); ++i)
        pts.push_back({fraction(c(rng), den), fraction(c(rng), den)});
    }
    for (const auto& w : region.topology().component_witnesses) pts.push_back(w);
    const std::vector<bool> slabs = region.contains(pts), sweep = region.contains_by_sweep(pts);
    int differ = 0, inside = 0;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      inside += slabs[i];
      if (slabs[i] != sweep[i]) {
        ++differ;
        UNSCOPED_INFO("point " << pts[i].first << ", " << pts[i].second << ": slabs " << slabs[i]);
      }
    }
    CHECK(differ == 0);
    CHECK(inside > 0);
  }
}

TEST_CASE("the stability probe agrees with the exact test on the boundary and off Hurwitz",
          "[geom][region]") {
  // n = 3, (a0, a1) with a2 = 2, a3 = 1: stable iff 0 < a0 < 2 a1. On a0 = 2 a1 the
  // polynomial has roots on the axis, and at a0 = 0 a root at zero: never stable, whatever
  // the intervals say. A leading coefficient that vanishes (k1 + k2 s + k1 s^2 at k1 = 0)
  // drops the degree: not stable either.
  const Section n3 = plane({Q(0), Q(0), Q(2), Q(1)}, 0, 1);
  const geom::StabilityProbe probe(n3);
  for (const Q& t : {fraction(1, 3), Q(1), fraction(7, 2), fraction(1, 1024), Q(1000)}) {
    INFO("t = " << t);
    CHECK_FALSE(probe.is_stable_at(2 * t, t));
    CHECK_FALSE(probe.is_stable_at(Q(0), t));
    CHECK(probe.is_stable_at(t, t));
    CHECK(probe.is_stable_at(2 * t - fraction(1, 1 << 30), t));
    CHECK_FALSE(probe.is_stable_at(2 * t + fraction(1, 1 << 30), t));
  }
  const Section drop = section({}, {Q(1), Q(0), Q(1)}, {Q(0), Q(1)});
  CHECK_FALSE(geom::StabilityProbe(drop).is_stable_at(Q(0), Q(1)));
  CHECK(geom::StabilityProbe(drop).is_stable_at(Q(1), Q(1)));
  // Another root region goes exact: the sector mu = 1 around the negative axis.
  Section sector = plane({Q(0), Q(0), Q(2), Q(1)}, 0, 1);
  sector.gamma = geom::Gamma::sector(Q(1), "test");
  const geom::StabilityProbe sector_probe(sector);
  for (const auto& [k1, k2] : {std::pair{Q(1), Q(1)}, std::pair{fraction(1, 4), Q(1)}, std::pair{Q(2), Q(3)}})
    CHECK(sector_probe.is_stable_at(k1, k2) == sector.is_stable_at(k1, k2));
}

TEST_CASE("sampled D-curve points lie exactly on the closed-form boundary", "[geom][region][sampling]") {
  // n = 4: a1 a2 a3 = a0 a3^2 + a1^2 a4 on the curve; n = 3: a0 a3 = a1 a2.
  const std::vector<Q> c4{Q(0), Q(0), Q(3), fraction(5, 2), Q(2)};
  const auto dd4 = geom::decompose(plane(c4, 0, 1));
  const auto b4 = geom::sample_dcurve(dd4, {});
  REQUIRE(b4.size() == 1);
  CHECK(b4[0].points.size() > 20);
  for (const auto& [a0, a1] : b4[0].points) CHECK(a1 * c4[2] * c4[3] == a0 * c4[3] * c4[3] + a1 * a1 * c4[4]);
  const std::vector<Q> c3{Q(0), Q(0), fraction(7, 3), Q(2)};
  const auto b3 = geom::sample_dcurve(geom::decompose(plane(c3, 0, 1)), {});
  REQUIRE(b3.size() == 1);
  for (const auto& [a0, a1] : b3[0].points) CHECK(a0 * c3[3] == a1 * c3[2]);
  // The x are increasing, and the sampling respects its budget.
  const auto dense = geom::sample_dcurve(dd4, {.max_points = 300});
  std::size_t total = 0;
  for (const auto& b : dense) {
    total += b.points.size();
    for (std::size_t i = 1; i < b.x.size(); ++i) CHECK(b.x[i - 1] < b.x[i]);
  }
  CHECK(total <= 300);
}

TEST_CASE("a D-curve with a pole is sampled in two branches", "[geom][region][sampling]") {
  // p0 = 1 + 2s + 3s^2 + s^3, p1 = 1 + s, p2 = s^2 - s: R1 = 1, I1 = 1, R2 = -x, I2 = -1,
  // so d = R1 I2 - R2 I1 = x - 1, while k1 d = R2 I0 - R0 I2 = x^2 - 5x + 1 is not zero at
  // x = 1: a pole (an asymptote) at x = 1.
  const Section s = section({Q(1), Q(2), Q(3), Q(1)}, {Q(1), Q(1)}, {Q(0), Q(-1), Q(1)});
  const auto dd = geom::decompose(s);
  REQUIRE(dd.has_curve());
  CHECK(sgn(dd.d.evaluate(Q(1))) == 0);
  const auto branches = geom::sample_dcurve(dd, {});
  CHECK(branches.size() == 2);
  for (const auto& b : branches)
    for (std::size_t i = 0; i < b.x.size(); ++i) {
      // Each sample is a crossing: P(j sqrt(x)) = 0 means R and I vanish at x.
      const auto& [k1, k2] = b.points[i];
      const Polynomial p = s.at(k1, k2);
      Q re = 0, im = 0, xp = 1;
      for (int k = 0; k <= p.degree(); k += 2, xp *= -b.x[i]) re += p[k] * xp;
      xp = 1;
      for (int k = 1; k <= p.degree(); k += 2, xp *= -b.x[i]) im += p[k] * xp;
      CHECK(sgn(re) == 0);
      CHECK(sgn(im) == 0);
    }
}

TEST_CASE("the exact box of a bounded region holds its extreme values", "[geom][region]") {
  // n = 4, a2 = a3 = a4 = 1: 0 < a0 < a1 - a1^2, so a0 ranges over (0, 1/4), with sup
  // a0 = 1/4 at a1 = 1/2, and a1 over (0, 1).
  const auto box = geom::ExactRegion(plane({Q(0), Q(0), Q(1), Q(1), Q(1)}, 0, 1)).exact_box();
  REQUIRE(box);
  const auto& b = *box;
  auto holds = [](const geom::ExtremeValue& e, const Q& v) { return e.lo <= v && v <= e.hi; };
  CHECK(holds(b.k1_inf, Q(0)));
  CHECK(holds(b.k1_sup, fraction(1, 4)));
  CHECK(holds(b.k2_inf, Q(0)));
  CHECK(holds(b.k2_sup, Q(1)));
  CHECK(b.k1_sup.at_k2 == Approx(0.5).margin(1e-9));
  CHECK(b.k1_sup.hi - b.k1_sup.lo < fraction(1, 1000000));
  // Unbounded and empty regions have no box.
  CHECK_FALSE(geom::ExactRegion(plane({Q(0), Q(0), Q(2), Q(1)}, 0, 1)).exact_box());
  CHECK_FALSE(geom::ExactRegion(plane({Q(0), Q(0), Q(0), Q(1)}, 0, 1)).exact_box());
}

TEST_CASE("the box's k2 extremes from horizontal strips are those of the swapped arrangement",
          "[geom][region]") {
  // Two independent methods: univariate resultants and one chord test per strip, against
  // the vertices of least and greatest x of a second CGAL arrangement, with k1 and k2
  // swapped (check_same_box says what must agree).
  auto with_gamma = [](Section s, geom::Gamma g) {
    s.gamma = g;
    return s;
  };
  struct Instance {
    const char* name;
    Section s;
  };
  const std::vector<Instance> instances{
      {"n=4 (a0,a1)", plane({Q(0), Q(0), Q(1), Q(1), Q(1)}, 0, 1)},
      {"n=5 (a0,a1)", plane({Q(0), Q(0), Q(10), Q(10), Q(5), Q(1)}, 0, 1)},
      {"n=6 (a0,a1)", plane({Q(0), Q(0), Q(60), Q(54), Q(28), Q(8), Q(1)}, 0, 1)},
      {"n=8 (a0,a1)", plane({Q(0), Q(0), Q(28), Q(56), Q(70), Q(56), Q(28), Q(8), Q(1)}, 0, 1)},
      {"n=6 (a1,a2)", plane({Q(1), Q(0), Q(0), Q(54), Q(28), Q(8), Q(1)}, 1, 2)},
      {"n=5 (a2,a3)", plane({Q(1), Q(5), Q(0), Q(0), Q(5), Q(1)}, 2, 3)},
      {"n=5 (a0,a1) in a sector", with_gamma(plane({Q(0), Q(0), Q(10), Q(10), Q(5), Q(1)}, 0, 1),
                                             geom::Gamma::sector(fraction(1, 2)))},
      {"n=4 (a0,a1) shifted", with_gamma(plane({Q(0), Q(0), Q(6), Q(4), Q(1)}, 0, 1),
                                         geom::Gamma::shift(fraction(1, 4)))},
      {"n=3 (a0,a1) in a disc", with_gamma(plane({Q(0), Q(0), Q(3), Q(1)}, 0, 1),
                                           geom::Gamma::disc(Q(-2), Q(1)))},
  };
  int compared = 0;
  std::string skipped;
  for (const auto& inst : instances) {
    INFO(inst.name);
    const geom::ExactRegion region(inst.s);
    const auto strips = region.exact_box();
    const auto swapped = region.exact_box_by_swapping();
    REQUIRE(strips.has_value() == swapped.has_value());
    if (!strips) {
      skipped += std::string(" ") + inst.name;
      continue;
    }
    ++compared;
    check_same_box(*strips, *swapped);
  }
  INFO("unbounded or empty:" << skipped);
  CHECK(compared >= 7);  // most instances are bounded: the comparison means something
}

TEST_CASE("horizontal strips and the swapped arrangement agree on random coefficient planes",
          "[geom][region][random]") {
  // Random planes (ai, aj) of random polynomials with small positive integer coefficients,
  // a third of them along the shifted axis: whenever the region is bounded and non-empty,
  // both methods give the same k2 extremes.
  std::mt19937_64 rng(stabgeom::test::seed() + 11);
  auto uniform = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  int bounded = 0;
  const int instances = stabgeom::test::scaled(200, 20);
  for (int k = 0; k < instances; ++k) {
    const int n = uniform(3, 6);
    std::vector<Q> c(static_cast<std::size_t>(n) + 1);
    for (auto& q : c) q = Q(uniform(1, 9));
    c.back() = Q(1);
    const int i = uniform(0, n - 2);
    const int j = uniform(i + 1, n - 1);
    std::string name = "n=" + std::to_string(n) + " (a" + std::to_string(i) + ",a" + std::to_string(j) + ") of";
    for (const Q& q : c) name += " " + stabgeom::to_string(q);
    Section sec = plane(c, i, j);
    if (uniform(0, 2) == 0) {
      sec.gamma = geom::Gamma::shift(fraction(1, 4));
      name += ", shift:1/4";
    }
    INFO(name);
    const geom::ExactRegion region(sec);
    const auto strips = region.exact_box();
    const auto swapped = region.exact_box_by_swapping();
    REQUIRE(strips.has_value() == swapped.has_value());
    if (!strips) continue;
    ++bounded;
    check_same_box(*strips, *swapped);
  }
  INFO(bounded << " of " << instances << " bounded");
  CHECK(bounded * 10 >= instances);  // enough bounded regions for the comparison to mean something
}
