// Exact building blocks shared by the catalogue's claims: stability, the regions and
// D-curves of coefficient planes, and the witnesses that re-check them.
#pragma once

#include <complex>
#include <functional>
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
// The same for any section.
PlaneRegion section_region(const geom::Section& section, bool with_convexity);
// A witness for the region: a stable point (non-empty) or the empty arrangement.
Witness region_witness(const PlaneRegion& r, const Coefficients& a, int i, int j);

// Sets e.plot to the (ai, aj) plane of a, and marks the instance's own point (ai, aj)
// when `mark_instance` (not for instances whose ai, aj are placeholders).
void plot_plane(Evaluation& e, const Coefficients& a, int i, int j, bool mark_instance);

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

// The largest value of f over the box [x_lo, x_hi] x [y_lo, y_hi], as well as a 15 x 15
// grid and local LN_SBPLX polishes (60 evaluations each) from its three best points find
// it; -inf for an empty box. Deterministic. For the inner problems of margins.
double best_in_box(const std::function<double(double, double)>& f, double x_lo, double x_hi, double y_lo,
                   double y_hi);

// The inner problem of emptiness claims: the best stability margin max over (a0, a1) of
// -max_real_part(P), searched in the box of the D-curve's positive extent (a 16 x 16 grid,
// then a local LN_SBPLX polish). Positive: a stable point was found, so the (a0, a1)
// region is not empty; a floating guide only (never a verdict). Deterministic.
double best_stability_margin_a0a1(const std::vector<double>& ascending);

// Floating polynomials (ascending), for margins.
using FloatPoly = std::vector<double>;
// The roots of a0 + a1 x + ... (leading zeros dropped; none for a constant): eigenvalues of
// the companion matrix.
std::vector<std::complex<double>> float_roots(const FloatPoly& ascending);
double evaluate(const FloatPoly& p, double x);
FloatPoly derivative(const FloatPoly& p);
// U(x) = a0 - a2 x + a4 x^2 - ... (first = 0) and V(x) = a1 - a3 x + ... (first = 1), in doubles.
FloatPoly hermite_biehler(const std::vector<double>& a, std::size_t first);
// The smallest relative value of the Wronskian f g' - f' g, divided by |f g'| + |f' g|, over
// a logarithmic grid of x in (0, R], R beyond every root of f and g (Cauchy's bound), and
// at x = 0 when `at_zero`: in [-1, 1], positive when the argument of f + j g increases
// all along (as far as the grid sees).
double min_relative_wronskian(const FloatPoly& f, const FloatPoly& g, bool at_zero);
// How well the roots of u and v (polynomials in x) are real, simple, positive and
// interlacing, starting with a root of u: the smallest gap between consecutive roots in
// the merged list, relative to the largest root, when the pattern holds; otherwise minus
// the worst defect (an imaginary part or a non-positive root, relative, or 1 for a
// broken alternation). Positive means "interlacing" as far as floating point can tell.
double interlacing_margin(const FloatPoly& u, const FloatPoly& v);
// The same for the roots of one polynomial: real, simple and positive.
double real_positive_roots_margin(const FloatPoly& p);

// "a0 = 1, a1 = 3/2" for details.
std::string describe(const Coefficients& a);

}  // namespace stabgeom::proofs
