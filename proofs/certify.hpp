// Certificates: rationalising a floating candidate and shrinking a counterexample.
#pragma once

#include <optional>
#include <vector>

#include "proofs/claim.hpp"

namespace stabgeom::proofs {

// The simplest rational within 2^-bits relative of v (or of the range's width, for ranges
// through zero), clamped into [lo, hi]; integers rounded; bits >= 53: v's exact value.
Q rational_near(const Parameter& p, double v, int bits = 12);

// The simplest rational within 2^-bits relative of each value (integers rounded), clamped
// into the parameter's range; fixed parameters keep their value. bits >= 53 gives the
// doubles' exact values.
Point rationalise(const Claim& c, const std::vector<double>& values, int bits = 12);

// A counterexample with small denominators: coordinate by coordinate, the continued-
// fraction convergents of the value are tried, simplest first, and the first that keeps
// the exact evaluation violated is kept; repeated until nothing changes. Returns the point
// itself when nothing simpler is violated. Precondition: c.evaluate(p).violated().
Point shrink(const Claim& c, const Point& p);

}  // namespace stabgeom::proofs
