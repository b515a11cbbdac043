// What the CLI and reports say about a region: exact topology plus sampled geometry.
//
// Strengths, stated in every field: topology (emptiness, components, boundedness) is
// exact (region.hpp); the bounding box and the grid picture are sampled on a rational grid
// whose membership is exact per point; non-convexity is a certificate (two stable rational
// points and an unstable rational point between them, each re-checked by the exact
// stability test); convexity is decided exactly from the boundary structure when every
// corner settles (region_geometry.hpp), and the sampled search runs beside it as a
// cross-check (a certificate against an exact "convex" is an internal error).
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "geom/region.hpp"
#include "geom/region_geometry.hpp"
#include "geom/section.hpp"

namespace stabgeom::geom {

struct Box {
  Q k1_lo, k1_hi, k2_lo, k2_hi;
};

struct RegionSummary {
  RegionTopology topology;
  DDecomposition decomposition;
  std::optional<ExactBox> exact_box;  // when non-empty and bounded
  Box view;                         // the plotted window (contains every feature found)
  int grid = 0;                     // grid x grid sample points in `view`
  std::vector<PointQ> grid_points;  // row-major, k2 from low to high
  std::vector<bool> grid_stable;
  std::optional<Box> bbox;          // of the stable grid points; absent when none
  BoundaryStructure boundary;
  ConvexityVerdict convexity;   // decided exactly where possible (region_geometry.hpp)
  // A non-convexity certificate: the exact verdict's, or else one found by the sampled
  // search (seeded random segments between stable grid points).
  std::optional<NonConvexity> nonconvexity;
  int segments_checked = 0;
  std::vector<std::optional<ComponentPolygon>> polygons;  // per component; bounded ones
  // (The plots sample the D-curve themselves, for their drawn size: reports/svg.hpp.)
};

struct SummaryOptions {
  int grid = 64;
  int segments = 2000;
  PolygonOptions polygon;
  std::uint64_t seed = 1;
  // Points the plotted window should also hold (a claim's instance marks), where they lie
  // near the region: within three times the framed box's size of it.
  std::vector<PointQ> show;
  // A window chosen by the user (region --window): the plot and the sampled grid use it
  // as given; nothing is framed. Decisions (emptiness, convexity, the exact box) do not
  // depend on it.
  std::optional<Box> window;
};

RegionSummary summarise_region(const Section& section, const SummaryOptions& options);

}  // namespace stabgeom::geom
