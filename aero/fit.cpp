#include "aero/fit.hpp"

#include <Eigen/Dense>

#include "geom/error.hpp"


namespace stabgeom::aero {

std::vector<double> polyfit(const std::vector<double>& x, const std::vector<double>& y, int degree) {
  STABGEOM_CHECK(x.size() == y.size() && degree >= 0 && x.size() > static_cast<std::size_t>(degree), "as many points as values, and more than the degree");
  const auto n = static_cast<Eigen::Index>(x.size());
  Eigen::MatrixXd v(n, degree + 1);
  Eigen::VectorXd b(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    double p = 1;
    for (int k = 0; k <= degree; ++k) v(i, k) = p, p *= x[static_cast<std::size_t>(i)];
    b(i) = y[static_cast<std::size_t>(i)];
  }
  const Eigen::VectorXd c = v.householderQr().solve(b);
  return std::vector<double>(c.data(), c.data() + c.size());
}

double polyval(const std::vector<double>& ascending, double x) {
  double r = 0;
  for (auto it = ascending.rbegin(); it != ascending.rend(); ++it) r = r * x + *it;
  return r;
}

std::vector<double> grid(double lo, double hi, int n) {
  std::vector<double> g;
  for (int i = 0; i <= n; ++i) g.push_back(i == n ? hi : lo + (hi - lo) * i / n);
  return g;
}

}  // namespace stabgeom::aero
