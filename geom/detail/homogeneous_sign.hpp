// Internal: the sign of an integer polynomial at a rational without rationals, and a fast
// enclosure of its simple root in an isolating interval.
//
// The sign of p(a/b), b > 0, for an integer polynomial p = sum_k c_k x^k of degree d, is
// the sign of the integer sum_k c_k a^k b^(d-k). Used where the sign is all that is asked
// and the degree is high: CGAL's bisection refinement of algebraic reals (through
// geom/detail/cgal_refine.hpp), whose defining polynomials are discriminants and
// resultants of degree in the hundreds, refined to hundreds of bits.
#pragma once

#include <gmp.h>

#include <cstddef>

#include "geom/rational.hpp"

namespace stabgeom::geom::detail {

// The sign (-1, 0 or 1) of sum_k c[k] a^k b^(d-k), d = count - 1, for b > 0: the balanced
// split above kSplitDegree coefficients at points of kSplitBits bits or more, Horner's rule
// otherwise (it wins where the products by a small a are cheap; bench/README.md).
int homogeneous_sign(const mpz_srcptr* c, std::size_t count, mpz_srcptr a, mpz_srcptr b);

// The integer sum_k c[k] a^k b^(d-k) itself, for b > 0, by Horner's rule (in `out`; 0 for
// count == 0): Polynomial::evaluate's value over the point's denominator.
void homogeneous_value(const mpz_srcptr* c, std::size_t count, mpz_srcptr a, mpz_srcptr b, Z& out);

// The two methods, for the tests and benchmarks that compare them.
// Horner's rule: one product by a and one by b^(d-k) (a shift if b is a power of two) per
// coefficient. Its partial values grow to the full size, so at degree d with L-bit a and b
// it costs about d^2 / 2 products of L-bit by (k L)-bit numbers.
int homogeneous_sign_horner(const mpz_srcptr* c, std::size_t count, mpz_srcptr a, mpz_srcptr b);
// The balanced split, E(block) = b^s E(left half) + a^s E(right half) for halves of s
// coefficients, bottom up: products of equal sizes, which GMP's sub-quadratic
// multiplication serves, and log d levels.
int homogeneous_sign_split(const mpz_srcptr* c, std::size_t count, mpz_srcptr a, mpz_srcptr b);

inline constexpr std::size_t kSplitDegree = 24;
inline constexpr std::size_t kSplitBits = 256;

// An interval [lo, hi] around one root of an integer polynomial: lo < hi with p(lo), p(hi)
// of opposite signs, none zero; or lo == hi, the root itself, when it is rational.
struct RootEnclosure {
  Q lo, hi;
};

// For p = sum c[k] x^k with exactly one root in the open interval (lo, hi), a simple one,
// and sign_lo = sign p(lo) != 0: an enclosure of that root inside [lo, hi] at most
// (hi - lo) 2^-bits wide. Abbott's quadratic interval refinement, in exact integers: each
// step cuts the interval into N pieces, guesses the root's piece by the secant through the
// ends, and tests the guess by two signs; a hit squares N, a miss halves its exponent and
// keeps the side the signs point to. So the bits gained per evaluation double while the
// guesses hit, against the one bit of a bisection.
RootEnclosure enclose_root(const mpz_srcptr* c, std::size_t count, const Q& lo, const Q& hi, int sign_lo,
                           unsigned long bits);

}  // namespace stabgeom::geom::detail
