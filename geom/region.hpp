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
// is a vertex or an asymptote), each sample is located in the arrangement (batched sweep)
// and classified by the exact stability test; two samples of one face that disagree would
// be a bug and raise an internal error.
//
// Cost: dominated by the arrangement; for the (a0, a1) plane of degree n the D-curve has
// degree about n/2 in each coordinate.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "geom/section.hpp"

namespace stabgeom::geom {

// An extreme value of a coordinate over the (bounded) region: an algebraic number inside
// [lo, hi] (width <= 2^-40 relative), approached at the boundary point (at_k1, at_k2).
struct ExtremeValue {
  Q lo, hi;
  double value = 0;
  double at_k1 = 0, at_k2 = 0;
};

// Exact bounding box of a bounded, non-empty region: the infimum and supremum of each
// coordinate. Faces are bounded by x-monotone arcs, so the extremes of k1 over a face are
// attained at vertices; the extremes of k2 come from the same arrangement with the
// coordinates swapped.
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
  // The exact box when the region is non-empty and bounded. Computed on each call: it
  // builds a second arrangement (the swapped curves), which costs about as much again
  // as the topology, so the topology alone does not pay for it.
  std::optional<ExactBox> exact_box() const;
  // Whether each point lies in the stable set, answered by locating it in the arrangement
  // (a point on a curve is not stable). Shares nothing with the stability test except the
  // face classification, so tests compare the two.
  std::vector<bool> contains(const std::vector<PointQ>& points) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// ExactRegion(section).topology().
RegionTopology region_topology(const Section& section);

}  // namespace stabgeom::geom
