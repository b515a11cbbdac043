// Polynomials over Q in several variables, sparse: monomial exponents -> coefficient, with no
// zero coefficient. std::map orders the monomials lexicographically, so the last one is the
// leading one, and multiplying by a monomial keeps the order. For the exact expansions of
// claim-language terms: QEPCAD B's input (solve_z3.cpp) and the symmetry check (symmetry.cpp).
#pragma once

#include <algorithm>
#include <map>
#include <vector>

#include "geom/rational.hpp"

namespace stabgeom::proofs::multivariate {

using Monomial = std::vector<unsigned>;
using Polynomial = std::map<Monomial, Q>;

// The constant c in `vars` variables (empty for 0).
inline Polynomial constant(std::size_t vars, const Q& c) {
  if (c == 0) return {};
  return {{Monomial(vars, 0), c}};
}
inline bool is_constant(const Polynomial& p) {
  return p.empty() || (p.size() == 1 && std::all_of(p.begin()->first.begin(), p.begin()->first.end(), [](unsigned e) { return e == 0; }));
}
inline bool is_one(const Polynomial& p) { return is_constant(p) && !p.empty() && p.begin()->second == 1; }

// a + b (sign > 0) or a - b.
inline Polynomial plus(const Polynomial& a, const Polynomial& b, int sign) {
  Polynomial r = a;
  for (const auto& [m, c] : b) {
    Q& x = r[m];
    x += sign > 0 ? c : -c;
    if (x == 0) r.erase(m);
  }
  return r;
}

inline Polynomial times(const Polynomial& a, const Polynomial& b) {
  Polynomial r;
  for (const auto& [ma, ca] : a)
    for (const auto& [mb, cb] : b) {
      Monomial m(ma.size());
      for (std::size_t i = 0; i < m.size(); ++i) m[i] = ma[i] + mb[i];
      Q& x = r[m];
      x += ca * cb;
      if (x == 0) r.erase(m);
    }
  return r;
}

}  // namespace stabgeom::proofs::multivariate
