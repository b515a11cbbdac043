#include "geom/companion.hpp"

#include <Eigen/Eigenvalues>

#include "geom/error.hpp"

namespace stabgeom::geom {
namespace {

// The companion matrix with ones below the diagonal and -a_i / a_n in the last column;
// its eigenvalues are the roots (EigenSolver for real, ComplexEigenSolver for complex
// entries, without eigenvectors, as MatrixBase::eigenvalues() chooses them).
template <class T>
std::vector<std::complex<double>> roots_of(std::span<const T> a) {
  if (a.size() < 2 || a.back() == T(0))
    throw InternalError("companion_roots: the degree must be at least 1, with a non-zero leading coefficient");
  const int n = static_cast<int>(a.size()) - 1;
  using Matrix = Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>;
  Matrix c = Matrix::Zero(n, n);
  for (int i = 1; i < n; ++i) c(i, i - 1) = T(1);
  for (int i = 0; i < n; ++i) c(i, n - 1) = -a[static_cast<std::size_t>(i)] / a.back();
  const Eigen::VectorXcd e = c.eigenvalues();
  return std::vector<std::complex<double>>(e.data(), e.data() + n);
}

}  // namespace

std::vector<std::complex<double>> companion_roots(std::span<const double> ascending) { return roots_of(ascending); }

std::vector<std::complex<double>> companion_roots(std::span<const std::complex<double>> ascending) {
  return roots_of(ascending);
}

}  // namespace stabgeom::geom
