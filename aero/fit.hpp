// Least-squares polynomial fits, as MATLAB's polyfit (which source A names), for checking
// what the text's fitted polynomials fit.
#pragma once

#include <vector>

namespace stabgeom::aero {

// The polynomial of degree `degree` (ascending coefficients) that minimises the sum of
// squared residuals at the points (x[i], y[i]); Householder QR of the Vandermonde matrix
// (Eigen). Preconditions: x.size() == y.size() > degree >= 0.
std::vector<double> polyfit(const std::vector<double>& x, const std::vector<double>& y, int degree);

// p(x) for ascending coefficients (Horner).
double polyval(const std::vector<double>& ascending, double x);

// n + 1 equally spaced points from lo to hi, both included.
std::vector<double> grid(double lo, double hi, int n);

}  // namespace stabgeom::aero
