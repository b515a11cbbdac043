// SVG plots of a region: the filled stable set, the D-curve, the boundary lines, the
// witness and certificate points, with axes, ticks and labels. Self-contained markup,
// deterministic to the byte for the same input.
#pragma once

#include <string>

#include "geom/region_summary.hpp"

namespace stabgeom::reports {

std::string region_svg(const geom::Section& section, const geom::RegionSummary& summary);

}  // namespace stabgeom::reports
