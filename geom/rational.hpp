// The exact rational type Q and its text form.
//
// Q is GMP's mpq_class, always canonical (lowest terms, positive denominator). Exact
// values enter only from text or from integers: never through a double literal.
#pragma once

#include <gmpxx.h>

#include <string>
#include <string_view>

namespace stabgeom {

using Q = mpq_class;
using Z = mpz_class;

// Limits on what parse_rational accepts, so that no input can exhaust memory.
inline constexpr std::size_t kMaxNumberLength = 10000;  // characters in one number
inline constexpr long kMaxDecimalExponent = 100000;     // |e| in 1e<e>

// Parses an exact rational: an integer ("-7"), a fraction of integers ("3/2", "-10/4"),
// or a decimal with optional exponent ("0.125", ".5", "1e-3", "2.5e+4"). Surrounding
// white space is not allowed. Throws Error id "bad-number" naming `place` when the text
// is not of that form, "zero-denominator" for n/0, "number-too-large" past the limits.
Q parse_rational(std::string_view text, std::string_view place);

// num/den in lowest terms. (mpq_class(num, den) does not reduce, and GMP's arithmetic
// assumes reduced operands: build fractions with this.) Precondition: den != 0.
inline Q fraction(long num, long den) {
  Q q(num, den);
  q.canonicalize();
  return q;
}

// The rational with the least denominator (then the least |numerator|) in the closed
// interval [lo, hi], by continued fractions. Precondition: lo <= hi.
Q simplest_between(const Q& lo, const Q& hi);

// The canonical text form: "p/q", or "p" when q = 1. parse_rational reads it back.
std::string to_string(const Q& q);

// Cheap, safe floating views. to_double is the nearest-or-truncated double (inf/0 outside
// the double range); to_enclosure returns lo <= q <= hi with lo, hi finite, or false when
// q is outside the normal double range (then no enclosure is claimed).
double to_double(const Q& q);
bool to_enclosure(const Q& q, double& lo, double& hi);

}  // namespace stabgeom
