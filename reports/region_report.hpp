// What `stabgeom region` prints of a summarised region (geom/region_summary.hpp): its
// JSON (the keys documented in docs/geometry-commands.md) and its terminal text. Both are
// renderings of the same summary, with the command that re-checks every witness.
#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>

#include "geom/region_summary.hpp"

namespace stabgeom::reports {

// The command that re-checks a point's Γ-stability on its own, or why none is needed.
std::string stability_recheck(const geom::Section& s, const geom::PointQ& p);

// `seed`: the convexity search's, as the summary was made with it.
// boundary_points: each polygon also carries "boundary_approx", its loops' vertices as
// doubles (region --boundary-points; the Python module's Region.boundary).
nlohmann::ordered_json region_json(const geom::Section& s, const geom::RegionSummary& r, std::uint64_t seed,
                                   bool boundary_points = false);
std::string region_text(const geom::Section& s, const geom::RegionSummary& r);

}  // namespace stabgeom::reports
