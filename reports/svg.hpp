// SVG plots of a region: the filled stable set, the D-curve, the boundary lines, the
// witness and certificate points, with axes, ticks and labels. Self-contained markup,
// deterministic to the byte for the same input.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "geom/region_summary.hpp"

namespace stabgeom::reports {

// A point marked on the plot, with its description as the tooltip: an instance's point (a
// black cross), a cusp (a green triangle) or a double point (a purple square).
struct SvgMark {
  enum class Kind { point, cusp, double_point };
  Kind kind = Kind::point;
  std::string what;
  double x = 0, y = 0;
};

// An extra curve (floating, for the eye): drawn dashed in orange, its name the tooltip.
struct SvgCurve {
  std::string what;
  std::vector<std::pair<double, double>> points;
};

// The Hurwitz region of the same plane, drawn beside a Γ-region (grey, outlined by its
// own D-curve) so that the margin Γ costs is visible.
struct SvgOutline {
  geom::Section section;  // the Γ-section with gamma = hurwitz
  geom::DDecomposition decomposition;
};
// The outline for a Γ-section's plot; nullopt for a Hurwitz section.
std::optional<SvgOutline> hurwitz_outline(const geom::Section& section);

// `id` prefixes the SVG's element ids, so that several plots can share one HTML page.
// The D-curves are sampled exactly for the drawn size, to a chord error under half a
// pixel. A bounded region is filled with its exact polygons; otherwise the region is
// shaded in horizontal strips cut where they meet the drawn boundary, each piece shaded
// when the exact test finds its middle stable (about 1000 exact tests). The legend below
// the plot lists every element drawn, one per line, wrapped, never cut.
std::string region_svg(const geom::Section& section, const geom::RegionSummary& summary,
                       const std::vector<SvgMark>& marks = {}, const std::string& id = "plot",
                       const std::vector<SvgCurve>& curves = {}, const SvgOutline* outline = nullptr);

}  // namespace stabgeom::reports
