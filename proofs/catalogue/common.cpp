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

void add_factor_parameters(std::vector<Parameter>& ps, int max_n) {
  ps.push_back(positive("r", 1, 16, 16));
  for (int j = 1; j <= max_n / 2; ++j) {
    ps.push_back(positive("b" + std::to_string(j), 1, 16, 16));
    ps.push_back(positive("c" + std::to_string(j), 1, 16, 16));
  }
}

}  // namespace stabgeom::proofs::builtin
