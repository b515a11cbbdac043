// Exact building blocks shared by the catalogue's claims: stability, the regions and
// D-curves of coefficient planes, and the witnesses that re-check them.
#pragma once

#include <complex>
#include <string>
#include <vector>

#include "geom/curve.hpp"
#include "geom/polynomial.hpp"
#include "geom/region.hpp"
#include "geom/region_geometry.hpp"
#include "proofs/claim.hpp"

namespace stabgeom::proofs {

using Coefficients = std::vector<Q>;  // a0, a1, ..., an ascending

geom::Polynomial polynomial(const Coefficients& a);
// Degree n = a.size() - 1 kept (a.back() != 0) and Hurwitz; exact.
bool is_stable(const Coefficients& a);
// "stabgeom hurwitz -- a0 ... an".
std::string hurwitz_command(const Coefficients& a);
Witness polynomial_witness(const std::string& what, const Coefficients& a);

// "stabgeom region --plane ai,aj --coeffs ..." (and the same for curve).
std::string plane_command(const std::string& command, const Coefficients& a, int i, int j);

// The (ai, aj) plane of the coefficients a (entries i, j ignored), its exact region and
// what the catalogue asks of it.
struct PlaneRegion {
  geom::Section section;
  geom::RegionTopology topology;
  geom::BoundaryStructure boundary;
  geom::ConvexityVerdict convexity;
  geom::DDecomposition dd;
};
PlaneRegion plane_region(const Coefficients& a, int i, int j, bool with_convexity);
// A witness for the region: a stable point (non-empty) or the empty arrangement.
Witness region_witness(const PlaneRegion& r, const Coefficients& a, int i, int j);

// The D-curve's double points for x in (0, inf) of the (ai, aj) plane.
geom::SelfIntersections plane_self_intersections(const Coefficients& a, int i, int j);

// The Hermite-Biehler polynomials in x = omega^2: U(x) = a0 - a2 x + a4 x^2 - ... (first = 0)
// and V(x) = a1 - a3 x + a5 x^2 - ... (first = 1).
geom::Polynomial hermite_biehler(const Coefficients& a, std::size_t first);

// P̂(s) = (a2 + 2 a4 s^2 + 3 a6 s^4 + ...) + s (a3 + 2 a5 s^2 + 3 a7 s^4 + ...), degree n - 2.
Coefficients p_hat(const Coefficients& a);

// Floating views for the search's margins (never for verdicts).
// The largest real part of the roots of a0 + a1 s + ... + an s^n (Eigen, companion matrix).
double max_real_part(const std::vector<double>& ascending);
// The same for complex coefficients.
double max_real_part(const std::vector<std::complex<double>>& ascending);

// The inner problem of emptiness claims: the best stability margin max over (a0, a1) of
// -max_real_part(P), searched in the box of the D-curve's positive extent (a 16 x 16 grid,
// then a local LN_SBPLX polish). Positive: a stable point was found, so the (a0, a1)
// region is not empty; a floating guide only (never a verdict). Deterministic.
double best_stability_margin_a0a1(const std::vector<double>& ascending);

// "a0 = 1, a1 = 3/2" for details.
std::string describe(const Coefficients& a);

}  // namespace stabgeom::proofs
