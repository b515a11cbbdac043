// Writing polynomials in tests: poly({a0, a1, ..., an}), ascending.
#pragma once

#include <initializer_list>
#include <vector>

#include "geom/polynomial.hpp"

namespace stabgeom::test {

inline geom::Polynomial poly(std::initializer_list<Q> ascending) { return geom::Polynomial(std::vector<Q>(ascending)); }

}  // namespace stabgeom::test
