#include "geom/gamma/model.hpp"

namespace stabgeom::geom {

namespace gamma {

void split_on_axis(const Polynomial& p, Polynomial& re, Polynomial& im) {
  std::vector<Q> r, i;
  for (int k = 0; k <= p.degree(); ++k) {
    const bool negate = (k / 2) % 2 == 1;
    std::vector<Q>& target = k % 2 == 0 ? r : i;
    target.push_back(negate ? Q(-p[k]) : p[k]);
  }
  re = Polynomial(std::move(r));
  im = Polynomial(std::move(i));
}

Polynomial combine(const Polynomial& p, const std::vector<Polynomial>& basis, int n) {
  std::vector<Q> out(static_cast<std::size_t>(n + 1));
  for (int k = 0; k <= p.degree(); ++k) {
    if (sgn(p[k]) == 0) continue;
    const Polynomial& b = basis[static_cast<std::size_t>(k)];
    for (int i = 0; i <= b.degree(); ++i) out[static_cast<std::size_t>(i)] += p[k] * b[i];
  }
  return Polynomial(std::move(out));
}

}  // namespace gamma
}  // namespace stabgeom::geom
