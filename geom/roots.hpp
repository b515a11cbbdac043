// Real roots of univariate rational polynomials, isolated exactly (Sturm sequences and
// bisection over Q). Light-weight: for the breakpoints of sampling and for small counts;
// the arrangement code uses CGAL's algebraic kernel instead.
#pragma once

#include <utility>
#include <vector>

#include "geom/polynomial.hpp"

namespace stabgeom::geom {

// Distinct real roots in the open interval (lo, hi), sorted, each as (a, b] with b - a <=
// width holding no other root, or a == b when the root is that rational.
// Precondition: p non-zero, lo < hi, width > 0.
std::vector<std::pair<Q, Q>> isolate_real_roots(const Polynomial& p, const Q& lo, const Q& hi,
                                                const Q& width);

// The distinct positive real roots, isolated to `width`, below the Cauchy bound.
std::vector<std::pair<Q, Q>> isolate_positive_roots(const Polynomial& p, const Q& width);

// The number of distinct real roots in (a, b]. Precondition: p non-zero, a < b.
int count_real_roots(const Polynomial& p, const Q& a, const Q& b);

// Whether p has a root at lo when lo == hi, or in (lo, hi] otherwise (the convention of
// isolating intervals); false for a constant or zero p. Precondition: lo <= hi.
bool has_root_in(const Polynomial& p, const Q& lo, const Q& hi);

// |roots| < 1 + max |a_k / a_n|.
Q cauchy_bound(const Polynomial& p);

}  // namespace stabgeom::geom
