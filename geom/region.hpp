// The stability region of a section as exact geometry: its topology decided exactly.
//
// Method: every boundary piece of the D-decomposition (section.hpp) is implicitised into a
// polynomial in (k1, k2) with integer coefficients — the D-curve by the resultant in x of
// d(x) k1 - n1(x) and d(x) k2 - n2(x), each family of singular lines by the resultant of
// its line with its frequency polynomial, the zero-root and infinite-root lines as they
// are — and the curves are arranged with CGAL's Arr_algebraic_segment_traits_2 (exact
// algebraic numbers, unbounded plane). The implicit curves contain more than the boundary
// (the images of x < 0 and complex x), but every point on them is unstable: it has a root
// on the axis, or a pair of roots symmetric about the origin, one of them on the right, or
// it lies on the infinite-root line. So every face is wholly stable or wholly unstable,
// the stable set is the union of the stable faces, and its connected components are the
// stable faces.
//
// Each face gets rational sample points: vertical lines at rationals between consecutive
// critical abscissae (vertices, vertical asymptotes and vertical components), and on each
// such line rationals between consecutive crossings. Every face is met (its leftmost point
// is a vertex or an asymptote), each sample is located in the arrangement (by vertical
// slabs, see contains()) and classified by the exact stability test; two samples of one
// face that disagree would be a bug and raise an internal error.
//
// Cost: dominated by the arrangement; for the (a0, a1) plane of degree n the D-curve has
// degree about n/2 in each coordinate.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "geom/curve.hpp"
#include "geom/section.hpp"

namespace stabgeom::geom {

// An extreme value of a coordinate over the (bounded) region: an algebraic number inside
// [lo, hi], the cell of the dyadic grid of spacing 2^(E - 40) that holds it (2^E <= |v| <
// 2^(E+1); lo == hi when v is a grid point), a function of the number alone; `value` is
// its nearest double. It is attained at the boundary point (at_k1, at_k2).
struct ExtremeValue {
  Q lo, hi;
  double value = 0;
  double at_k1 = 0, at_k2 = 0;
};

// Exact bounding box of a bounded, non-empty region: the infimum and supremum of each
// coordinate. Faces are bounded by x-monotone arcs, so the extremes of k1 over a face are
// attained at vertices. The extremes of k2 come from horizontal strips: between
// consecutive critical values of k2 (horizontal tangents, singular points, crossings and
// asymptotes of the curves, as roots of univariate resultants) a horizontal line meets
// the stable set for all or none of its positions, which one rational line per strip
// decides. `at` is the boundary point where the extreme is attained, as doubles: a vertex
// of the arrangement for k1 (correctly rounded); for k2, the extreme correctly rounded and
// the simplest rational on the region's chord within 2^-200 (relative) of it.
struct ExactBox {
  ExtremeValue k1_inf, k1_sup, k2_inf, k2_sup;
};

struct RegionTopology {
  bool empty = true;
  int components = 0;       // connected components of the stable set
  bool unbounded = false;   // some component is unbounded
  std::vector<PointQ> component_witnesses;  // one stable rational point per component
  std::vector<bool> component_unbounded;
  std::optional<std::string> never_stable;  // why no point can be stable, when known upfront
  // Size of the exact computation, for reports and benchmarks.
  int curves = 0, vertices = 0, edges = 0, faces = 0, samples = 0;
};

// How the D-curve (x in (0, inf)) meets the stable set. The curve is cut at breakpoints:
// x = 0, its poles, its vertical and horizontal tangents and singular points, its
// inflections, its crossings with the boundary lines, and its double points. Between two
// consecutive breakpoints a piece meets no other boundary piece and does not turn, so it
// borders the same faces all along; one rational point of each piece is located exactly
// in the arrangement (by the vertical slabs of contains(), on an edge) to find them.
struct Breakpoint {
  Q lo, hi;         // the breakpoint lies in [lo, hi] (lo == hi: exactly that rational)
  Polynomial poly;  // its only root in [lo, hi]; zero when only the enclosure is known
                    // (double points, whose parameter comes from two-variable solving)
};

struct CurvePiece {
  int lo_break = 0;    // the piece is the open arc between breakpoints lo_break and
  int hi_break = -1;   // hi_break (-1: x -> infinity)
  Q lo, mid;           // rational parameters inside it: lo just above breakpoint lo_break,
  std::optional<Q> hi; // hi just below breakpoint hi_break (absent at infinity)
  // The stable component on the left and on the right of the direction of increasing x
  // (-1: that side is unstable).
  int left = -1, right = -1;
  int curvature = 0;  // the sign of X'Y'' - Y'X'' on the piece: +1 turns left, -1 right
};

// One step along the boundary of a stable component, with the component on its left.
struct BoundaryItem {
  enum class Kind {
    piece,     // a D-curve piece, walked forward (increasing x) or backward
    line,      // a segment of a boundary line with rational coefficients
    other,     // a segment of an irrational singular line (or a curve not recognised)
    infinity,  // the boundary passes through infinity (unbounded component)
  };
  Kind kind = Kind::piece;
  int piece = -1;
  bool forward = true;
  std::optional<Line> line;
  // For lines: rational points on the line, within about 2^-50 of the segment's ends; for
  // other: rational approximations of the ends.
  PointQ from, to;
};

struct ComponentBoundary {
  std::vector<std::vector<BoundaryItem>> loops;  // the outer loop first, then the holes
  bool slit = false;        // some boundary arc has this component on both sides
  int isolated_points = 0;  // isolated boundary points inside the component
};

struct BoundaryStructure {
  std::vector<Breakpoint> breaks;  // sorted; breaks[0] is x = 0
  std::vector<CurvePiece> pieces;  // sorted by x
  std::vector<ComponentBoundary> components;  // as in RegionTopology::component_witnesses
  // The D-curve's double points, which cut it into pieces (absent without a D-curve).
  std::optional<SelfIntersections> self_intersections;
  // Set when the structure could not be built, with the reason (then the vectors are
  // empty): the curve retraces itself, or a piece's point fell on a vertex repeatedly.
  std::optional<std::string> unsupported;
};

// The exact region: the arrangement, its faces classified, and exact membership queries.
class ExactRegion {
 public:
  explicit ExactRegion(const Section& section);
  ~ExactRegion();
  ExactRegion(ExactRegion&&) noexcept;
  ExactRegion& operator=(ExactRegion&&) noexcept;

  const Section& section() const;
  const DDecomposition& decomposition() const;
  const RegionTopology& topology() const;
  // The exact box when the region is non-empty and bounded. Computed on each call
  // (univariate resultants and root isolation; the topology alone does not pay for it).
  std::optional<ExactBox> exact_box() const;
  // The same box from a second arrangement of the swapped curves, whose vertices of least
  // and greatest x are the k2-extremes: what exact_box() did until 2026-12-18, at about the
  // cost of the topology again. exact_box() falls back on it when two curves share a
  // component (a resultant vanishes); the tests compare the two.
  std::optional<ExactBox> exact_box_by_swapping() const;
  // Whether each point lies in the stable set, answered by locating it in the arrangement
  // (a point on a curve is not stable). Shares nothing with the stability test except the
  // face classification, so tests compare the two.
  // Rational points off the critical verticals (vertices, asymptotes) are located by
  // vertical slabs (one root isolation per curve and vertical line); the rest, and every
  // point in contains_by_sweep(), by CGAL's batched point location. The same faces either
  // way, which the tests compare; the slabs take 0.3 to 0.5 of the sweep's time on a
  // freshly built region (bench/region_bench, BM_Contains), their cost the root isolations.
  std::vector<bool> contains(const std::vector<PointQ>& points) const;
  std::vector<bool> contains_by_sweep(const std::vector<PointQ>& points) const;
  // How the D-curve borders the stable components, and the components' boundary loops.
  // Computed on each call (a few point locations and univariate root isolations).
  BoundaryStructure boundary() const;

 private:
  std::vector<bool> contains_impl(const std::vector<PointQ>& points, bool sweep) const;

  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// ExactRegion(section).topology().
RegionTopology region_topology(const Section& section);

}  // namespace stabgeom::geom
