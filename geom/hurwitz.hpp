// Hurwitz stability: where the roots of a real polynomial lie relative to the imaginary axis.
//
// Every test here answers the same question: how many roots (with multiplicity) lie in
// the open right half-plane, on the imaginary axis, and in the open left half-plane.
// P is Hurwitz (stable) iff all of its roots lie in the open left half-plane.
//
// Conventions, shared by every test:
//  - leading zero coefficients are not roots "at infinity": the degree is the true degree
//    of the polynomial (Polynomial trims them; the double versions skip them);
//  - the sign of the leading coefficient does not matter (P and -P have the same roots);
//  - a non-zero constant has no roots and counts as Hurwitz: {0, 0, 0};
//  - the zero polynomial has no root count: Error id "zero-polynomial".
//
// Which test to use:
//  - count_roots_certified: the default. An interval Routh scheme (double intervals, the
//    same on P shifted off the axis both ways, then MPFI at 212 bits) answers when every
//    sign it uses is certain; otherwise it falls back to the exact test. Never wrong.
//  - is_hurwitz / is_hurwitz_certified: the same stages for a yes/no question, stopping at
//    the first sign that rules stability out; AffineHurwitzFilter: their interval stages
//    for many points of a family p0 + k1 p1 + k2 p2.
//  - count_roots_fraction_free / count_roots_rational: exact, every degenerate case.
//  - count_roots_floating / count_roots_eigen: plain floating point, for comparison only;
//    they can be wrong near the boundary (and are, see tests/geom/hurwitz_test.cpp).
#pragma once

#include <optional>
#include <span>
#include <vector>

#include "geom/polynomial.hpp"
#include "geom/uncertain.hpp"

namespace stabgeom::geom {

struct RootCounts {
  int rhp = 0;   // open right half-plane
  int axis = 0;  // imaginary axis, s = 0 included
  int lhp = 0;   // open left half-plane

  int degree() const noexcept { return rhp + axis + lhp; }
  bool is_hurwitz() const noexcept { return rhp == 0 && axis == 0; }
  friend bool operator==(const RootCounts&, const RootCounts&) = default;
};

// Largest degree the floating, Eigen and interval tests take (their scratch space is on
// the stack); the exact tests have no such limit.
inline constexpr int kMaxFloatingDegree = 128;

// Exact, over the integers (coefficients scaled to a primitive integer polynomial).
// Routh's scheme is the Euclidean algorithm on the even and odd parts of P(jω); it is run
// here as a generalised Sturm chain with primitive pseudo-remainders (fraction-free), so
// that a zero in the first column (a degree drop by more than one) and an all-zero row (a
// common factor: roots symmetric about the origin, axis roots among them) are ordinary
// cases, not ε-tricks. The common factor's real roots in ω, counted with multiplicity by
// Sturm chains of its successive gcds with its derivative, are the axis roots.
// Cost: O(n^2) big-integer operations per chain, times the largest axis multiplicity.
RootCounts count_roots_fraction_free(const Polynomial& p);

// Exact, the same algorithm over the rationals (field division, no scaling).
RootCounts count_roots_rational(const Polynomial& p);

// Interval enclosures of a polynomial's coefficients, built once so that repeated
// certified tests pay no conversion. `usable` is false when a coefficient is outside the
// normal double range or the degree exceeds kMaxFloatingDegree; the test then goes exact.
struct IntervalView {
  explicit IntervalView(const Polynomial& p);
  std::vector<double> lo, hi;  // ascending
  bool usable = true;
};

struct CertifiedCounts {
  RootCounts counts;
  bool exact_fallback = false;  // true when neither interval stage could decide a sign
};

// Certified fast test: the regular Routh scheme in interval arithmetic, first in double
// intervals (CGAL::Interval_nt); where a sign is not certain there, the same scheme on P
// shifted by +d and by -d (a small power of two), which decides the tables that break
// down because roots lie symmetric about the axis off it; then in MPFI at 212 bits from
// the exact coefficients; when a first-column entry's sign is still not certain (an exact
// zero, axis roots, or too little precision) it answers with count_roots_fraction_free.
// Precondition for the two-argument form: `view` was built from `p`.
CertifiedCounts count_roots_certified(const Polynomial& p);
CertifiedCounts count_roots_certified(const Polynomial& p, const IntervalView& view);

// The certified test's verdict alone, for a yes/no question: the interval stages stop at
// the first first-column sign that rules stability out, so an unstable polynomial usually
// costs a fraction of a table. The same answer as count_roots_certified(p).counts.is_hurwitz().
struct CertifiedVerdict {
  bool hurwitz = false;
  bool exact_fallback = false;  // as in CertifiedCounts
};
CertifiedVerdict is_hurwitz_certified(const Polynomial& p, const IntervalView& view);
bool is_hurwitz(const Polynomial& p);

// The double-interval stages of is_hurwitz_certified for the affine family
// p0 + k1 p1 + k2 p2 at many rational points (grids, segment checks, pictures): the
// coefficients' enclosures are built once, and each point's polynomial is enclosed from
// them without exact arithmetic. is_hurwitz_at answers whether the point's polynomial has
// degree max(deg p0, deg p1, deg p2) and is Hurwitz; unknown where the intervals leave
// that open (then ask the exact test, e.g. Section::is_stable_at). Never wrong.
class AffineHurwitzFilter {
 public:
  AffineHurwitzFilter(const Polynomial& p0, const Polynomial& p1, const Polynomial& p2);
  Truth is_hurwitz_at(const Q& k1, const Q& k2) const;

 private:
  int degree_;
  bool usable_ = false;
  std::vector<double> enclosures_;  // per coefficient: p0 lo, hi, p1 lo, hi, p2 lo, hi
};

// Plain floating Routh array, in place (no allocation): ε for a zero first-column entry,
// the auxiliary polynomial's derivative for an all-zero row. Coefficients ascending.
RootCounts count_roots_floating(std::span<const double> ascending);

// Eigenvalues of the companion matrix (Eigen); a root with |Re| <= 1e-8 (1 + |root|)
// counts as on the axis. Coefficients ascending.
RootCounts count_roots_eigen(std::span<const double> ascending);

}  // namespace stabgeom::geom

namespace stabgeom::geom {

// Sector stability with oscillation degree mu > 0 (the roots inside a sector about the
// negative real axis): every root s has Re s < 0 and |Im s| < mu |Re s|, i.e. damping ratio
// above 1 / sqrt(1 + mu^2). Decided exactly: with s = w (mu - j), a root of P becomes
// w = s (mu + j) / (mu^2 + 1), in the open left half-plane iff mu Re s < Im s; the roots of
// a real P come in conjugate pairs, so all of them are iff |Im s| < -mu Re s for every root.
// Q(w) = P(w (mu - j)) = A(w) + j B(w) is Hurwitz iff the real A^2 + B^2 is (its roots are
// those of Q and their conjugates): `sector_polynomial` is that A^2 + B^2, of degree 2n.
// Precondition: mu > 0.
Polynomial sector_polynomial(const Polynomial& p, const Q& mu);
bool is_sector_stable(const Polynomial& p, const Q& mu);

}  // namespace stabgeom::geom
