// Shared by the catalogue files: the two source texts and small helpers.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "proofs/claim.hpp"
#include "proofs/predicates.hpp"

namespace stabgeom::proofs::builtin {

inline const std::string kSourceA = "000_0d285ed1fe5fe2cc.txt (Nikolaev 2022)";
inline const std::string kSourceB1 = "001_36da8447c8788462.txt (Nikolaev 2023, Hilbert's 16th problem, mod. 1)";
inline const std::string kSourceB2 = "001_36da8447c8788462.txt (Galkin, Kuzin 2023, autonomous micromechanical vertical gyros)";

inline Parameter positive(const std::string& name, long lo_num, long lo_den, long hi) {
  return {name, fraction(lo_num, lo_den), Q(hi)};
}
inline Parameter fixed(const std::string& name, const Q& v) { return {name, v, v}; }
// A range sampled uniformly (not log-uniformly), with its boundary cases.
inline Parameter linear(const std::string& name, const Q& lo, const Q& hi, std::vector<Q> special = {}) {
  return {name, lo, hi, true, false, std::move(special)};
}

// Whether v rounds to `printed`, given to `digits` decimals: |v - printed| <= 10^-digits / 2.
inline bool rounds_to(const Q& v, const Q& printed, int digits) {
  Q unit = 1;
  for (int i = 0; i < digits; ++i) unit /= 10;
  return abs(v - printed) <= unit / 2;
}

// The degree n, the first parameter of the claims that range over degrees (an integer).
inline int degree_of(const Point& p) { return static_cast<int>(p[0].get_num().get_si()); }

// Stable monic polynomials of degree n parametrised completely by their factors: floor(n/2)
// quadratics s^2 + b_j s + c_j (b_j, c_j > 0: a pair of roots in the open left half-plane,
// real or complex) and, for odd n, one linear factor s + r (r > 0).
Coefficients from_factors(int n, const Point& p, std::size_t first);
// The same in doubles, for margins: v holds the parameters as doubles.
std::vector<double> from_factors(int n, const std::vector<double>& v, std::size_t first);
// The parameters that from_factors reads, starting at `first`: r, b1, c1, ..., for n up to max_n.
void add_factor_parameters(std::vector<Parameter>& ps, int max_n);

// n in [min_n, max_n] and the factor parameters: stable monic polynomials of those degrees.
std::vector<Parameter> stable_space(int min_n, int max_n);

// The same, and factors d2..d(max_n - 1) in [1/2, 2] that scale a2..a(n-1): a2..an near
// stable ones, so that both empty and non-empty (a0, a1) regions occur. The coefficients
// (a0 = a1 = 0, exact or in doubles for margins) from such a point.
std::vector<Parameter> perturbed_stable_space(int min_n, int max_n);
Coefficients perturbed_stable(const Point& p, int max_n);
std::vector<double> perturbed_stable(const std::vector<double>& v, int max_n);

// p with parameter i set to v, or nullopt when v lies outside that parameter's range: for
// the projections of Claim::boundaries.
std::optional<Point> with_parameter(const std::vector<Parameter>& ps, Point p, std::size_t i, const Q& v);

// Whether the algebraic number a (the only root of a.poly in (lo, hi], or lo == hi) is v.
bool equals(const geom::AlgebraicNumber& a, const Q& v);

// The positive roots of p and q merged in increasing order, as labels (0: p, 1: q);
// nullopt when p and q have a common factor (a shared root: no strict interlacing).
std::optional<std::vector<int>> merged_positive_roots(const geom::Polynomial& p, const geom::Polynomial& q);

}  // namespace stabgeom::proofs::builtin
