#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <random>

#include "geom/error.hpp"
#include "geom/gamma.hpp"
#include "geom/region.hpp"
#include "geom/region_geometry.hpp"
#include "tests/support/seed.hpp"

using stabgeom::fraction;
using stabgeom::Q;
using stabgeom::geom::Gamma;
using stabgeom::geom::Polynomial;
using stabgeom::geom::Section;
namespace geom = stabgeom::geom;

namespace {

Q q(const char* text) { return stabgeom::parse_rational(text, "test"); }

Polynomial poly(std::vector<Q> c) { return Polynomial(std::move(c)); }

Section plane(std::vector<Q> c, int i, int j, const Gamma& gamma) {
  Section s = Section::coefficient_plane(c, i, j);
  s.gamma = gamma;
  return s;
}

Q abs(const Q& x) { return sgn(x) < 0 ? Q(-x) : x; }

}  // namespace

TEST_CASE("root regions read and print as hurwitz, shift:S, sector:M, disc:C,R", "[geom][gamma]") {
  for (const char* text : {"hurwitz", "shift:1/2", "shift:-3", "sector:2", "sector:7/4", "disc:0,1", "disc:-1,1/2"}) {
    const Gamma g = geom::parse_gamma(text, "--gamma");
    CHECK(g.spec() == text);
    CHECK(geom::parse_gamma(g.spec(), "--gamma") == g);
  }
  CHECK(geom::parse_gamma("shift:0.25", "--gamma") == Gamma::shift(fraction(1, 4)));
  CHECK(geom::parse_gamma("disc:1,2", "x").region_text() == "|s - 1| < 2");
  CHECK(geom::parse_gamma("disc:-1/2,2", "x").region_text() == "|s + 1/2| < 2");
  CHECK(geom::parse_gamma("disc:0,1", "x").region_text() == "|s| < 1");
  CHECK(geom::parse_gamma("sector:3", "x").region_text() == "Re s < 0 and |Im s| < 3 |Re s|");
  for (const char* bad : {"", "hurwitz:1", "shift", "shift:", "sector:0", "sector:-1", "disc:0", "disc:0,0", "disc:0,-1",
                          "disk:0,1", "shift:x", "sector:1/0"}) {
    INFO(bad);
    try {
      geom::parse_gamma(bad, "--gamma");
      FAIL("accepted");
    } catch (const stabgeom::Error& e) {
      CHECK(e.id() == "bad-gamma");
      CHECK_THAT(e.what(), Catch::Contains("--gamma"));
    }
  }
}

TEST_CASE("Γ-stability of polynomials with known roots", "[geom][gamma]") {
  const Polynomial p = poly({Q(2), Q(3), Q(1)});  // (s + 1)(s + 2)
  CHECK(geom::is_gamma_stable(p, Gamma::hurwitz()));
  CHECK(geom::is_gamma_stable(p, Gamma::shift(q("0.99"))));
  CHECK_FALSE(geom::is_gamma_stable(p, Gamma::shift(Q(1))));  // the root -1 on the line
  CHECK(geom::is_gamma_stable(p, Gamma::shift(Q(-5))));
  CHECK(geom::is_gamma_stable(p, Gamma::sector(fraction(1, 100))));  // real roots: any sector
  // s^2 + 2 s + 2: roots -1 ± j, on the rays of the sector with mu = 1.
  const Polynomial c = poly({Q(2), Q(2), Q(1)});
  CHECK_FALSE(geom::is_gamma_stable(c, Gamma::sector(Q(1))));
  CHECK(geom::is_gamma_stable(c, Gamma::sector(q("1.0001"))));
  CHECK(geom::is_gamma_stable(c, Gamma::disc(Q(-1), q("1.0001"))));
  CHECK_FALSE(geom::is_gamma_stable(c, Gamma::disc(Q(-1), Q(1))));  // on the circle
  CHECK_FALSE(geom::is_gamma_stable(c, Gamma::disc(Q(0), Q(1))));   // |root| = sqrt 2
  // (s - 1/2)(s + 1/2) = s^2 - 1/4: Schur, not Hurwitz; the disc's left end C - R = -1/2.
  const Polynomial s = poly({fraction(-1, 4), Q(0), Q(1)});
  CHECK(geom::is_gamma_stable(s, Gamma::disc(Q(0), Q(1))));
  CHECK_FALSE(geom::is_gamma_stable(s, Gamma::hurwitz()));
  CHECK_FALSE(geom::is_gamma_stable(s, Gamma::disc(Q(0), fraction(1, 2))));
  CHECK_FALSE(geom::is_gamma_stable(s, Gamma::disc(fraction(1, 2), Q(1))));  // -1/2 at C - R
}

TEST_CASE("the sector's D-curve of s^2 + a1 s + a0 has its root on the ray", "[geom][gamma]") {
  // A root t(-1 + j mu): a1 = 2t, a0 = t^2 (1 + mu^2).
  const Q mu = fraction(3, 2);
  const auto dd = geom::decompose(plane({Q(0), Q(0), Q(1)}, 0, 1, Gamma::sector(mu)));
  REQUIRE(dd.has_curve());
  for (int k = 1; k <= 12; ++k) {
    const Q t = fraction(k, 5);
    const auto p = dd.curve_point(t);
    REQUIRE(p);
    CHECK(p->first == t * t * (1 + mu * mu));
    CHECK(p->second == 2 * t);
  }
  REQUIRE(dd.zero_root);  // the vertex s = 0: a0 = 0
  CHECK(sgn(dd.zero_root->b) == 0);
}

TEST_CASE("Γ-regions agree with their closed forms and the exact point test on 10^4 random points",
          "[geom][gamma][random]") {
  std::mt19937_64 rng(stabgeom::test::seed() + 20);
  using Point = std::pair<Q, Q>;
  struct Case {
    const char* name;
    Section s;
    std::function<bool(const Q&, const Q&)> closed_form;
    int span;
    std::vector<Point> extra;  // points on special lines, which random points rarely hit
    int components = 1;
  };
  const Q mu = 2, mu2 = fraction(1, 2), sigma = fraction(1, 2), a2 = 3, b2 = fraction(1, 2);
  std::vector<Case> cases;
  // Damping ratio above 1/sqrt(1 + mu^2): a0 > 0, a1 > 0, (1 + mu^2) a1^2 > 4 a0.
  for (const Q& m : {mu, mu2})
    cases.push_back({"sector quadratic", plane({Q(0), Q(0), Q(1)}, 0, 1, Gamma::sector(m)),
                     [m](const Q& a0, const Q& a1) { return sgn(a0) > 0 && sgn(a1) > 0 && (1 + m * m) * a1 * a1 > 4 * a0; },
                     4,
                     {{Q(1), Q(0)}, {Q(0), Q(1)}, {Q(1), Q(1)}, {1 + m * m, Q(2)}}});
  // P(s - sigma) Hurwitz: a1 > 2 sigma, a0 - sigma a1 + sigma^2 > 0.
  for (const Q& sg : {sigma, Q(-1)})
    cases.push_back({"shifted quadratic", plane({Q(0), Q(0), Q(1)}, 0, 1, Gamma::shift(sg)),
                     [sg](const Q& a0, const Q& a1) { return a1 > 2 * sg && a0 - sg * a1 + sg * sg > 0; },
                     4,
                     {{fraction(1, 4), Q(1)}, {Q(0), Q(1)}}});
  // Cubic s^3 + 3 s^2 + a1 s + a0 shifted by 1/2: b2 b1 > b0 > 0, b2 > 0 for P(s - 1/2).
  cases.push_back({"shifted cubic", plane({Q(0), Q(0), a2, Q(1)}, 0, 1, Gamma::shift(sigma)),
                   [&](const Q& a0, const Q& a1) {
                     const Q c2 = a2 - 3 * sigma, c1 = a1 - 2 * a2 * sigma + 3 * sigma * sigma,
                             c0 = a0 - a1 * sigma + a2 * sigma * sigma - sigma * sigma * sigma;
                     return sgn(c2) > 0 && sgn(c0) > 0 && c2 * c1 > c0;
                   },
                   6,
                   {}});
  // Schur (Jury), z^2 + a1 z + a0: |a0| < 1, |a1| < 1 + a0.
  cases.push_back({"Schur quadratic", plane({Q(0), Q(0), Q(1)}, 0, 1, Gamma::disc(Q(0), Q(1))),
                   [](const Q& a0, const Q& a1) { return abs(a0) < 1 && abs(a1) < 1 + a0; },
                   2,
                   {{Q(0), Q(0)}, {Q(1), Q(0)}, {Q(0), Q(1)}}});
  // Schur (Jury), z^3 + a2 z^2 + a1 z + a0 with a2 = 1/2:
  // P(1) > 0, -P(-1) > 0, |a0| < 1, 1 - a0^2 > |a0 a2 - a1|.
  cases.push_back({"Schur cubic", plane({Q(0), Q(0), b2, Q(1)}, 0, 1, Gamma::disc(Q(0), Q(1))),
                   [&](const Q& a0, const Q& a1) {
                     return 1 + b2 + a1 + a0 > 0 && 1 - b2 + a1 - a0 > 0 && abs(a0) < 1 && 1 - a0 * a0 > abs(a0 * b2 - a1);
                   },
                   2,
                   {}});
  // Roots in |s + 1| < 1/2: s = -1 + w/2 maps it to Schur in w, 4 P = w^2 + (2 a1 - 4) w + 4 (1 - a1 + a0).
  cases.push_back({"disc(-1, 1/2) quadratic", plane({Q(0), Q(0), Q(1)}, 0, 1, Gamma::disc(Q(-1), fraction(1, 2))),
                   [](const Q& a0, const Q& a1) {
                     const Q c0 = 4 * (1 - a1 + a0), c1 = 2 * a1 - 4;
                     return abs(c0) < 1 && abs(c1) < 1 + c0;
                   },
                   3,
                   {{Q(1), Q(2)}}});
  // The disc in a plane through the leading coefficient, 1/4 + a1 z + a2 z^2: the points with
  // a2 = 0 have degree 1 and are not stable, though their neighbours may be.
  cases.push_back({"Schur (a1, a2)", plane({fraction(1, 4), Q(0), Q(0)}, 1, 2, Gamma::disc(Q(0), Q(1))),
                   [](const Q& a1, const Q& lead) {
                     if (sgn(lead) == 0) return false;
                     const Q c0 = fraction(1, 4) / lead, c1 = a1 / lead;
                     return abs(c0) < 1 && abs(c1) < 1 + c0;
                   },
                   3,
                   {{Q(0), Q(0)}, {fraction(1, 8), Q(0)}, {Q(0), Q(1)}},
                   2});  // a2 > 1/4 and a2 < -1/4: P and -P have the same roots

  for (const Case& c : cases) {
    INFO(c.name << " along " << c.s.gamma.spec());
    auto coord = [&] { return fraction(std::uniform_int_distribution<long>(-c.span * 256, c.span * 256)(rng), 256); };
    std::vector<Point> pts = c.extra;
    for (int i = 0; i < stabgeom::test::scaled(10000, 500); ++i) pts.push_back({coord(), coord()});
    const geom::ExactRegion region(c.s);
    const std::vector<bool> inside = region.contains(pts);
    int stable = 0, disagreements = 0;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const bool closed = c.closed_form(pts[i].first, pts[i].second);
      const bool exact = c.s.is_stable_at(pts[i].first, pts[i].second);
      stable += closed;
      if (closed != exact || closed != inside[i]) {
        ++disagreements;
        UNSCOPED_INFO("point " << pts[i].first << ", " << pts[i].second << ": closed form " << closed << ", point test "
                               << exact << ", region " << inside[i]);
      }
    }
    CHECK(disagreements == 0);
    CHECK(stable > 0);
    CHECK(stable < static_cast<int>(pts.size()));
    CHECK(region.topology().components == c.components);
  }
}

TEST_CASE("convexity of Γ-regions is decided exactly, vertical D-curves and ends at x = inf included",
          "[geom][gamma][convexity]") {
  auto convexity = [](const Section& s) {
    const geom::ExactRegion r(s);
    return geom::decide_convexity(s, r.decomposition(), r.topology(), r.boundary());
  };
  // The Schur triangle of z^2 + a1 z + a0: its D-curve is the vertical segment a0 = 1 (a
  // constant coordinate), which ends at x = inf in the corner (1, 2) where the root -1 is.
  const auto triangle = convexity(plane({Q(0), Q(0), Q(1)}, 0, 1, Gamma::disc(Q(0), Q(1))));
  CHECK(triangle.convex == stabgeom::Truth::yes);
  CHECK(triangle.corners == 3);
  CHECK(triangle.undecided_corners == 0);
  // The Hurwitz quadrant of s^2 + a1 s + a0: a horizontal D-curve on a1 = 0.
  CHECK(convexity(plane({Q(0), Q(0), Q(1)}, 0, 1, Gamma::hurwitz())).convex == stabgeom::Truth::yes);
  // Jury's cubic slice with a2 = 1/2: the intersection of two half-planes, a strip, the
  // region under a concave arc and the region over a convex one.
  CHECK(convexity(plane({Q(0), Q(0), fraction(1, 2), Q(1)}, 0, 1, Gamma::disc(Q(0), Q(1)))).convex ==
        stabgeom::Truth::yes);
  // The sector region of quadratics lies over a concave arc (a1 = 2 sqrt(a0 / (1 + mu^2))).
  const auto sector = convexity(plane({Q(0), Q(0), Q(1)}, 0, 1, Gamma::sector(Q(1))));
  CHECK(sector.convex == stabgeom::Truth::no);
  REQUIRE(sector.certificate);
  const Section s = plane({Q(0), Q(0), Q(1)}, 0, 1, Gamma::sector(Q(1)));
  CHECK(s.is_stable_at(sector.certificate->p.first, sector.certificate->p.second));
  CHECK(s.is_stable_at(sector.certificate->q.first, sector.certificate->q.second));
  CHECK_FALSE(s.is_stable_at(sector.certificate->between.first, sector.certificate->between.second));
}

TEST_CASE("plot samples keep the chord error under half a pixel inside the window", "[geom][region][sampling]") {
  // The n = 6 (a0, a1) D-curve, drawn 550 x 400 pixels over [0, 35] x [-5, 90].
  const auto dd = geom::decompose(Section::coefficient_plane(
      std::vector<Q>{Q(0), Q(0), Q(60), Q(54), Q(28), Q(8), Q(1)}, 0, 1));
  geom::SamplingOptions so;
  so.max_points = 20000;
  so.tolerance = 0.5;
  so.scale_k1 = 550.0 / 35, so.scale_k2 = 400.0 / 95;
  so.window = {0, 35, -5, 90};
  const auto branches = geom::sample_dcurve(dd, so);
  std::size_t total = 0, inside = 0;
  for (const auto& b : branches) {
    total += b.points.size();
    for (std::size_t i = 0; i + 1 < b.points.size(); ++i) {
      const auto px = [&](const geom::PointQ& p) {
        return std::pair{stabgeom::to_double(p.first) * so.scale_k1, stabgeom::to_double(p.second) * so.scale_k2};
      };
      const auto [ax, ay] = px(b.points[i]);
      const auto [bx, by] = px(b.points[i + 1]);
      const auto m = dd.curve_point((b.x[i] + b.x[i + 1]) / 2);
      REQUIRE(m);
      const auto [mx, my] = px(*m);
      const bool seen = std::min({ax, bx, mx}) <= 35 * so.scale_k1 && std::max({ax, bx, mx}) >= 0 &&
                        std::min({ay, by, my}) <= 90 * so.scale_k2 && std::max({ay, by, my}) >= -5 * so.scale_k2;
      if (!seen) continue;
      ++inside;
      const double len = std::hypot(bx - ax, by - ay);
      CHECK(std::fabs((bx - ax) * (my - ay) - (by - ay) * (mx - ax)) / len <= 0.5);
    }
  }
  CHECK(total < static_cast<std::size_t>(so.max_points));  // the tolerance, not the cap, ended it
  CHECK(inside > 20);
}
