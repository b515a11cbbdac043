// Affine 2-D sections of coefficient space and their D-decomposition.
//
// A section is P(s; k1, k2) = p0(s) + k1 p1(s) + k2 p2(s) with rational polynomials; the
// plane of two coefficients (ai, aj) is the section p1 = s^i, p2 = s^j. Its degree N is
// the largest degree of p0, p1, p2; a point (k1, k2) is *stable* when P has degree N there
// and is Hurwitz. (Where the coefficient of s^N vanishes a root has gone to infinity: that
// line is a boundary of its own, and no point on it counts as stable.)
//
// The D-decomposition: the boundary of the stable set lies in the union of
//  - the D-curve, where a root crosses the axis at s = ±jω, ω > 0. With x = ω² and
//    P(jω) = R(x) + jω I(x) for each of p0, p1, p2, the crossing condition is the linear
//    system R1 k1 + R2 k2 = -R0, I1 k1 + I2 k2 = -I0, solved by Cramer's rule:
//    k1 = n1(x)/d(x), k2 = n2(x)/d(x), polynomials in x (the curve is even in ω);
//  - the singular lines: at x0 > 0 where the system has rank one and is consistent, a whole
//    line of the plane has the root jω0 (for same-parity planes such as (a0, a2) there is
//    no curve, d ≡ 0, and these lines are the whole boundary);
//  - the line P(0) = 0 (a root at s = 0) and the line where the coefficient of s^N vanishes.
//
// Along another contour Γ (gamma.hpp) the same structure holds, because Γ has a rational
// parametrisation and the crossing conditions stay affine in (k1, k2):
//  - shift and disc: the section's Hurwitz image (p0, p1, p2 each replaced by
//    hurwitz_image) is decomposed; its x = ω² runs along Γ (for the disc x = 0 is s = C + R
//    and x -> inf is s = C - R), its zero-root line is where P has a root at Γ's first real
//    point (s = -SIGMA, s = C + R), its infinite-root line the other end (the disc's
//    s = C - R; for the shift, the degree drop as before);
//  - sector: with s = t(-1 + jMU) on the upper ray, P(s) = R(t) + j t I(t), and x = t in
//    (0, inf); the zero-root line is the vertex s = 0. The lower ray is the conjugate.
// Every point of the implicitised pieces (region.hpp) is still unstable: for a complex
// parameter t the roots t(-1 + jMU) and t(-1 - jMU) are both roots and cannot both lie in
// the open sector; for the transforms, as in the Hurwitz case.
#pragma once

#include <array>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "geom/gamma.hpp"
#include "geom/hurwitz.hpp"
#include "geom/polynomial.hpp"

namespace stabgeom::geom {

using PointQ = std::pair<Q, Q>;

struct Section {
  Polynomial p0, p1, p2;
  std::string k1_name = "k1", k2_name = "k2";
  Gamma gamma;  // the root region; stable means Γ-stable

  // The (ai, aj) plane, i < j, of the polynomial with ascending `coefficients` (their
  // entries at i and j are ignored). The degree N is coefficients.size() - 1, so aj may be
  // the leading coefficient. Throws Error "bad-plane" unless 0 <= i < j <= N.
  static Section coefficient_plane(std::span<const Q> coefficients, int i, int j);

  int degree() const;
  Polynomial at(const Q& k1, const Q& k2) const;
  // Degree N at (k1, k2) and Γ-stable; decided exactly (certified test).
  bool is_stable_at(const Q& k1, const Q& k2) const;
};

// Many stability questions on one section (grids, segment checks, pictures): the same
// answers as Section::is_stable_at. For the Hurwitz region the double-interval filter
// answers first, from enclosures of p0, p1, p2 built once (no exact polynomial per point);
// the exact test answers where it cannot, and for every other region. Holds a reference:
// the section must outlive the probe.
class StabilityProbe {
 public:
  explicit StabilityProbe(const Section& section);
  bool is_stable_at(const Q& k1, const Q& k2) const;

 private:
  const Section& section_;
  std::optional<AffineHurwitzFilter> filter_;
};

// a k1 + b k2 + c = 0, not both a and b zero.
struct Line {
  Q a, b, c;
  friend bool operator==(const Line&, const Line&) = default;
};

// Lines r0(x0) + k1 r1(x0) + k2 r2(x0) = 0 at the positive roots x0 of `at`.
struct SingularLines {
  Polynomial at, r0, r1, r2;
};

struct DDecomposition {
  // The D-curve for x in (0, inf): (k1, k2) = (n1(x), n2(x)) / d(x); no common factor.
  // All three are zero when the system is singular for every x (no curve).
  Polynomial n1, n2, d;
  std::vector<SingularLines> singular;
  std::optional<Line> zero_root;      // P(0) = 0; absent when P(0) does not depend on k
  std::optional<Line> infinite_root;  // coefficient of s^N = 0; absent when constant
  // The disc only: P's own coefficient of s^N = 0, where the degree drops without a root
  // crossing Γ (the root leaves through infinity, outside the disc). No point on it is
  // stable by the degree convention, so it bounds faces like the other lines.
  std::optional<Line> degree_drop;
  // Set when no point of the section can be stable, with the reason.
  std::optional<std::string> never_stable;

  bool has_curve() const { return !d.is_zero(); }
  // The curve point at rational x > 0; empty where d(x) = 0.
  std::optional<PointQ> curve_point(const Q& x) const;
};

// Exact points of the D-curve at rational x > 0, in branches separated by the poles
// (roots of d). Breakpoints come first: the positive roots of d, n1, n2 and of the
// numerators of dk1/dx and dk2/dx (axis crossings and tangencies) are isolated exactly and
// both ends of each isolating interval are sampled; then segments whose midpoint leaves
// the chord by more than `tolerance` times the diagonal of the samples so far are halved,
// up to `max_points`. Points with a coordinate beyond `clip` in absolute value end a
// branch (the curve runs off to an asymptote or to infinity).
struct CurveBranch {
  std::vector<Q> x;
  std::vector<PointQ> points;
};
struct SamplingOptions {
  int max_points = 4000;
  double tolerance = 2e-3;
  double clip = 1e6;
  // When positive, the tolerance is relative to this length (say, the plotted window's
  // diagonal) instead of the diagonal of the samples.
  double reference_size = 0;
  // When both are positive, deviations are measured with k1 scaled by scale_k1 and k2 by
  // scale_k2 (pixels per unit, for a plot) and `tolerance` is in those units (0.5: a chord
  // error under half a pixel); then segments wholly on one side of `window` (k1_lo, k1_hi,
  // k2_lo, k2_hi: the plotted window) are not refined.
  double scale_k1 = 0, scale_k2 = 0;
  std::array<double, 4> window{};
};
std::vector<CurveBranch> sample_dcurve(const DDecomposition& dd, const SamplingOptions& options);

// The D-curve's velocity up to the positive factor 1/d^2: (n1' d - n1 d', n2' d - n2 d'),
// so dk1/dx = first / d^2 and dk2/dx = second / d^2.
std::pair<Polynomial, Polynomial> curve_velocity(const DDecomposition& dd);

// The positive x of the curve's special points (poles, axis crossings, tangencies), as
// isolating intervals of width <= width.
std::vector<std::pair<Q, Q>> critical_frequencies(const DDecomposition& dd, const Q& width);

// Along section.gamma. Throws Error "degenerate-section" when p1 and p2 are linearly
// dependent (no 2-D section) or when the crossing system is singular at every frequency
// (the boundary is not a curve).
DDecomposition decompose(const Section& section);

}  // namespace stabgeom::geom
