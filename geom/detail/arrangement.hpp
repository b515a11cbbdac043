// Internal: the exact arrangement behind ExactRegion, shared by the two translation units
// that include CGAL's algebraic arrangement headers: region_exact.cpp builds and classifies
// it, region_boundary.cpp walks the stable faces' boundaries. Not part of the public
// headers: each includer pays about a minute of compilation for it.
#pragma once

#include <CGAL/Arr_algebraic_segment_traits_2.h>
#include <CGAL/Arr_extended_dcel.h>
#include <CGAL/Arr_point_location_result.h>
#include <CGAL/Arrangement_2.h>

#include <optional>
#include <vector>

#include "geom/detail/cgal_bridge.hpp"
#include "geom/region.hpp"

namespace stabgeom::geom::detail {

using Traits = CGAL::Arr_algebraic_segment_traits_2<Integer>;
static_assert(std::is_same_v<Traits::Polynomial_2, P2>);
static_assert(std::is_same_v<Traits::Algebraic_real_1, Real>);

// What classification finds out about a face, stored in the face itself.
struct FaceData {
  bool classified = false;
  bool stable = false;
  int component = -1;  // its index in RegionTopology::component_witnesses; -1 when unstable
};

using Arrangement = CGAL::Arrangement_2<Traits, CGAL::Arr_face_extended_dcel<Traits, FaceData>>;
using Face = Arrangement::Face_const_handle;
using Halfedge = Arrangement::Halfedge_const_handle;
using Location = CGAL::Arr_point_location_result<Arrangement>::Type;

// The implicit equation a + b k1 + c k2 = 0 of a line, in Z[k1, k2].
P2 line_polynomial(const Line& line);

// Locates points given in xy-lexicographic order; the batched sweep reports them in that
// order, which is checked.
std::vector<Location> locate_sorted(const Arrangement& arr, const std::vector<PointQ>& pts);

// The same locations, found by vertical slabs between the arrangement's `critical`
// abscissae (sorted: ExactRegion::Impl::critical); points on a critical vertical and slabs
// that cannot be read off are left to the sweep.
std::vector<Location> locate_by_slabs(const Arrangement& arr, const std::vector<Real>& critical,
                                      const std::vector<PointQ>& sorted);

// The face a location lies in; empty on a vertex or an edge.
std::optional<Face> face_at(const Location& l);

// A vertex's coordinates as the nearest doubles, the same in every run.
// CGAL's Point_2::to_double() rounds its current isolating intervals, whose refinement
// depends on the order of earlier queries (and that on addresses): its last bits vary.
std::pair<double, double> stable_doubles(const Arrangement::Point_2& p);

}  // namespace stabgeom::geom::detail

namespace stabgeom::geom {

struct ExactRegion::Impl {
  Section section;
  DDecomposition dd;
  std::vector<detail::P2> polys;  // the implicit boundary curves; the D-curve's first
  RegionTopology topology;
  detail::Traits traits;
  detail::Arrangement arr{&traits};
  std::vector<detail::Face> component_faces;  // the stable faces, in witness order
  std::vector<detail::Real> critical;  // the arrangement's critical abscissae, sorted
};

}  // namespace stabgeom::geom
