// SVG plots of a region: the filled stable set, the D-curve, the boundary lines, the
// witness and certificate points, with axes, ticks and labels. Self-contained markup,
// deterministic to the byte for the same input.
#pragma once

#include <string>
#include <vector>

#include "geom/region_summary.hpp"

namespace stabgeom::reports {

// A point marked on the plot: "cusp" (green triangle), "double-point" (purple square) or
// anything else (a black cross), with its description as the tooltip.
struct SvgMark {
  std::string kind, what;
  double x = 0, y = 0;
};

// An extra curve (floating, for the eye): drawn dashed in orange, its name the tooltip.
struct SvgCurve {
  std::string what;
  std::vector<std::pair<double, double>> points;
};

// `id` prefixes the SVG's element ids, so that several plots can share one HTML page.
std::string region_svg(const geom::Section& section, const geom::RegionSummary& summary,
                       const std::vector<SvgMark>& marks = {}, const std::string& id = "plot",
                       const std::vector<SvgCurve>& curves = {});

}  // namespace stabgeom::reports
