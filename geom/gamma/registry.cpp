// The registry of root regions: one line per model (hurwitz first: the default). A new Γ is
// a new file in this folder and its line here; --gamma, the claim language and the help
// texts read their names from this list.
#include "geom/gamma/model.hpp"

namespace stabgeom::geom {
namespace gamma {
const RootRegion& hurwitz();  // gamma/hurwitz.cpp
const RootRegion& shift();    // gamma/shift.cpp
const RootRegion& sector();   // gamma/sector.cpp
const RootRegion& disc();     // gamma/disc.cpp
}  // namespace gamma

const std::vector<const RootRegion*>& root_regions() {
  static const std::vector<const RootRegion*> all = {&gamma::hurwitz(), &gamma::shift(), &gamma::sector(), &gamma::disc()};
  return all;
}

}  // namespace stabgeom::geom
