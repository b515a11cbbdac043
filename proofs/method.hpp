// How a verdict was reached: a closed type, so that a method nobody handles is a compile
// error and no string decides what a rerun command says (recheck.hpp).
#pragma once

#include <optional>
#include <string_view>

#include "geom/rational.hpp"

namespace stabgeom::proofs {

enum class Method {
  random,  // seeded exact points only
  search,  // the random baseline, then the NLopt search of the claim's margin
  prove,   // the decision procedures (prove.hpp), the sampling verdict where they give up
};
// "random", "search", "prove": the JSON and command-line names.
std::string_view to_string(Method m);
// The inverse of to_string; nullopt for a name that is none.
std::optional<Method> method_named(std::string_view name);
using stabgeom::to_string;  // Q's, not hidden by the overload above

}  // namespace stabgeom::proofs
