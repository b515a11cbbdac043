// Exact geometry of a stable region from its boundary structure (region.hpp): convexity
// decided exactly, the polygonal region with exact rational vertices, its area, and
// where points of the D-curve lie.
//
// Convexity. The stable set is open; its closure is convex iff it is connected and
// locally convex at every point (Tietze–Nakajima), and an open set is convex iff its
// closure is and it has no hole, slit or isolated boundary point inside. Local convexity
// on a boundary loop walked with the component on the left: every D-curve piece turns left
// or is straight (the sign of X'Y'' - Y'X'' is constant on a piece and read exactly at a
// rational point), every line is straight, and at every corner the walk turns left (or goes
// straight on). Corner directions are exact where the corner is a root of a known
// polynomial (the curve meeting a rational line: the cross product is a polynomial in x,
// its sign at the breakpoint found by root isolation) and certified by interval arithmetic
// otherwise (double points); a corner that neither settles, or one on an irrational
// singular line, is "undecided" and weakens the verdict to "sampled" for that corner.
//
// The polygonal region: each boundary loop of a bounded component as a polygon whose
// vertices are exact rational points of the true boundary — D-curve points at rational x
// on the boundary pieces (the pieces end within 2^-36 in x of their corners) and rational
// points on the rational boundary lines. Vertices on an irrational singular line are
// rational approximations, and say so.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "geom/curve.hpp"
#include "geom/region.hpp"
#include "geom/uncertain.hpp"

namespace stabgeom::geom {

struct NonConvexity {
  PointQ p, q, between;  // p, q stable, between = p + t (q - p) unstable
  Q t;
};

// Two stable rational points whose midpoint is unstable, each re-checked by the exact
// stability test. Used by the convexity analysis; exposed for tests.
std::optional<NonConvexity> midpoint_certificate(const Section& s, const PointQ& p, const PointQ& q);

struct ConvexityVerdict {
  Truth convex = Truth::unknown;  // unknown: not decided exactly (see undecided_corners)
  // "exact" (every arc and corner decided exactly), or "undecided" when some corners
  // could not be settled (then convex is null unless a violation was found elsewhere).
  std::string strength;
  std::string reason;              // why convex or why not, in words
  std::optional<std::pair<double, double>> where;  // the violation, rounded
  std::optional<NonConvexity> certificate;        // for convex == false, when constructed
  int arcs = 0, corners = 0, undecided_corners = 0;
};

ConvexityVerdict decide_convexity(const Section& section, const DDecomposition& dd, const RegionTopology& topology,
                                  const BoundaryStructure& boundary);

struct PolygonOptions {
  int vertices = 2000;  // target number of vertices over all loops (at least 8 per piece)
};

struct ComponentPolygon {
  std::vector<std::vector<PointQ>> loops;  // outer loop counter-clockwise, then holes
  std::optional<Q> area;                   // exact, when the denominators stay small
  double area_approx = 0;
  bool on_boundary = true;  // every vertex is exactly on the true boundary
};

// One polygon per bounded component (absent for unbounded ones), in component order.
std::vector<std::optional<ComponentPolygon>> polygonal_region(const DDecomposition& dd, const BoundaryStructure& b,
                                                              const PolygonOptions& options);

// Where the D-curve point at the parameter t (x = omega^2) lies: "boundary" when a stable
// component touches it — t lies on a piece that borders one, or t is a breakpoint and a
// piece ending there borders one — and "outside" otherwise; "undecided" when t cannot be
// placed (a root too close to a breakpoint to separate, with no polynomial to tell). A
// point of the D-curve is never inside: it has a root on the imaginary axis. t.poly may be
// zero when t is only an enclosure (a double point's t1 or t2, as in SelfIntersection).
std::string locate_on_curve(const BoundaryStructure& b, AlgebraicNumber t);

}  // namespace stabgeom::geom
