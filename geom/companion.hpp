// The roots of a polynomial in floating point: the eigenvalues of its companion matrix
// (Eigen's Hessenberg QR iterations). For the search's margins and for comparisons with the
// exact tests, never for a verdict. Eigen's eigensolvers are expensive to compile (about
// 15 s of CPU for the real one, 19 s for the complex one at -O3), so they are instantiated
// here once, behind this small header.
#pragma once

#include <complex>
#include <span>
#include <vector>

namespace stabgeom::geom {

// The n roots of a0 + a1 s + ... + an s^n, in Eigen's order. Precondition: n >= 1 and
// an != 0 (trim the zero leading coefficients first).
std::vector<std::complex<double>> companion_roots(std::span<const double> ascending);
std::vector<std::complex<double>> companion_roots(std::span<const std::complex<double>> ascending);

}  // namespace stabgeom::geom
