// What the CLI and reports say about a region: exact topology plus sampled geometry.
//
// Strengths, stated in every field: topology (emptiness, components, boundedness) is
// exact (region.hpp); the bounding box and the grid picture are sampled on a rational grid
// whose membership is exact per point; non-convexity is a certificate (two stable rational
// points and an unstable rational point between them, each re-checked by the exact
// stability test); convexity itself is only "no violation found" here.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "geom/region.hpp"
#include "geom/section.hpp"

namespace stabgeom::geom {

struct Box {
  Q k1_lo, k1_hi, k2_lo, k2_hi;
};

struct NonConvexity {
  PointQ p, q, between;  // p, q stable, between = p + t (q - p) unstable
  Q t;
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
  std::optional<NonConvexity> nonconvexity;
  int segments_checked = 0;
  std::vector<CurveBranch> curve;   // exact D-curve samples for plotting
};

struct SummaryOptions {
  int grid = 64;
  int segments = 2000;
  std::uint64_t seed = 1;
  SamplingOptions sampling;
};

RegionSummary summarise_region(const Section& section, const SummaryOptions& options);

}  // namespace stabgeom::geom
