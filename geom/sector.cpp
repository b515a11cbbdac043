#include "geom/error.hpp"
#include "geom/hurwitz.hpp"

namespace stabgeom::geom {

Polynomial sector_polynomial(const Polynomial& p, const Q& mu) {
  STABGEOM_CHECK(sgn(mu) > 0, "the sector slope mu is positive");
  std::vector<Q> a, b;
  Q c = 1, d = 0;  // (mu - j)^k = c + j d
  for (int k = 0; k <= p.degree(); ++k) {
    a.push_back(p[k] * c);
    b.push_back(p[k] * d);
    const Q c_next = c * mu + d, d_next = d * mu - c;
    c = c_next, d = d_next;
  }
  const Polynomial re(a), im(b);
  return re * re + im * im;
}

bool is_sector_stable(const Polynomial& p, const Q& mu) { return is_hurwitz(sector_polynomial(p, mu)); }

}  // namespace stabgeom::geom
