#include "geom/roots.hpp"

#include <algorithm>

#include "geom/error.hpp"

namespace stabgeom::geom {
namespace {

std::vector<Polynomial> sturm_sequence(const Polynomial& p) {
  std::vector<Polynomial> s{p, p.derivative()};
  while (!s.back().is_zero()) {
    Polynomial q, r;
    divide(s[s.size() - 2], s.back(), q, r);
    s.push_back(Q(-1) * r);
  }
  s.pop_back();
  return s;
}

int variations(const std::vector<Polynomial>& s, const Q& x) {
  int v = 0, prev = 0;
  for (const auto& f : s) {
    const int sg = f.sign_at(x);
    if (sg == 0) continue;
    if (prev != 0 && sg != prev) ++v;
    prev = sg;
  }
  return v;
}

// Roots in (a, b] of the square-free p, counted by its Sturm sequence.
int count(const std::vector<Polynomial>& s, const Q& a, const Q& b) { return variations(s, a) - variations(s, b); }

}  // namespace

int count_real_roots(const Polynomial& p, const Q& a, const Q& b) {
  STABGEOM_CHECK(!p.is_zero() && a < b, "a non-zero polynomial on a proper interval");
  if (p.degree() <= 0) return 0;
  return count(sturm_sequence(square_free_part(p)), a, b);
}

bool has_root_in(const Polynomial& p, const Q& lo, const Q& hi) {
  if (p.degree() <= 0) return false;
  if (lo == hi) return p.sign_at(lo) == 0;
  return count_real_roots(p, lo, hi) > 0;
}

Q cauchy_bound(const Polynomial& p) {
  STABGEOM_CHECK(p.degree() >= 0, "a non-zero polynomial");
  Q m = 0;
  for (int k = 0; k < p.degree(); ++k) m = std::max(m, Q(abs(p[k] / p.leading())));
  return m + 1;
}

std::vector<std::pair<Q, Q>> isolate_real_roots(const Polynomial& p, const Q& lo, const Q& hi,
                                                const Q& width) {
  STABGEOM_CHECK(!p.is_zero() && lo < hi && width > 0, "a non-zero polynomial, a proper interval, a positive width");
  std::vector<std::pair<Q, Q>> out;
  if (p.degree() <= 0) return out;
  const Polynomial sf = square_free_part(p);  // square-free part
  const auto s = sturm_sequence(sf);
  // Half-open intervals (a, b]: a root at a split point belongs to the left part.
  std::vector<std::pair<Q, Q>> stack{{lo, hi}};
  while (!stack.empty()) {
    auto [a, b] = stack.back();
    stack.pop_back();
    const int c = count(s, a, b);
    if (c == 0) continue;
    if (c == 1 && sf.sign_at(b) == 0) {
      if (b != hi) out.push_back({b, b});
      continue;
    }
    if (c == 1 && b - a <= width) {
      out.push_back({a, b});
      continue;
    }
    const Q m = (a + b) / 2;
    stack.push_back({m, b});
    stack.push_back({a, m});
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::vector<std::pair<Q, Q>> isolate_positive_roots(const Polynomial& p, const Q& width) {
  if (p.degree() <= 0) return {};
  return isolate_real_roots(p, Q(0), cauchy_bound(p), width);
}

}  // namespace stabgeom::geom
