#include "proofs/catalogue/common.hpp"

namespace stabgeom::proofs::builtin {

Coefficients from_factors(int n, const Point& p, std::size_t first) {
  geom::Polynomial prod({Q(1)});
  if (n % 2 == 1) prod = prod * geom::Polynomial({p[first], Q(1)});
  for (int j = 0; j < n / 2; ++j)
    prod = prod * geom::Polynomial({p[first + 2 + 2 * static_cast<std::size_t>(j)],
                                    p[first + 1 + 2 * static_cast<std::size_t>(j)], Q(1)});
  const auto c = prod.coefficients();
  return Coefficients(c.begin(), c.end());
}

std::vector<double> from_factors(int n, const std::vector<double>& v, std::size_t first) {
  std::vector<double> prod{1.0};
  auto times = [&](const std::vector<double>& f) {
    std::vector<double> r(prod.size() + f.size() - 1, 0.0);
    for (std::size_t i = 0; i < prod.size(); ++i)
      for (std::size_t j = 0; j < f.size(); ++j) r[i + j] += prod[i] * f[j];
    prod = r;
  };
  if (n % 2 == 1) times({v[first], 1.0});
  for (int j = 0; j < n / 2; ++j)
    times({v[first + 2 + 2 * static_cast<std::size_t>(j)], v[first + 1 + 2 * static_cast<std::size_t>(j)], 1.0});
  return prod;
}

void add_factor_parameters(std::vector<Parameter>& ps, int max_n) {
  ps.push_back(positive("r", 1, 16, 16));
  for (int j = 1; j <= max_n / 2; ++j) {
    ps.push_back(positive("b" + std::to_string(j), 1, 16, 16));
    ps.push_back(positive("c" + std::to_string(j), 1, 16, 16));
  }
}

}  // namespace stabgeom::proofs::builtin
