// Crossings of a polyline with itself, by CGAL's exact segment sweep: the cross-check of
// the exact self-intersection finder (curve.hpp) on sampled curves.
#pragma once

#include <vector>

#include "geom/section.hpp"

namespace stabgeom::geom {

// The points where two segments of the open polyline v0 v1 ... vm meet, other than the
// shared vertex of consecutive segments; exact rationals (the vertices are), sorted.
// Uses CGAL::compute_intersection_points over a rational kernel.
std::vector<PointQ> polyline_self_crossings(const std::vector<PointQ>& vertices);

}  // namespace stabgeom::geom
