#include "proofs/catalogue/common.hpp"

#include <algorithm>

#include "geom/roots.hpp"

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

std::vector<Parameter> stable_space(int min_n, int max_n) {
  std::vector<Parameter> ps{{"n", Q(min_n), Q(max_n), false, true}};
  add_factor_parameters(ps, max_n);
  return ps;
}

std::vector<Parameter> perturbed_stable_space(int min_n, int max_n) {
  std::vector<Parameter> ps = stable_space(min_n, max_n);
  for (int k = 2; k < max_n; ++k) ps.push_back({"d" + std::to_string(k), fraction(1, 2), Q(2)});
  return ps;
}

namespace {
// Where d2 sits: after n, r and the max_n / 2 pairs (b, c).
std::size_t first_scale(int max_n) { return 2 + 2 * static_cast<std::size_t>(max_n / 2); }
}  // namespace

Coefficients perturbed_stable(const Point& p, int max_n) {
  const int n = degree_of(p);
  Coefficients a = from_factors(n, p, 1);
  for (int k = 2; k < n; ++k) a[static_cast<std::size_t>(k)] *= p[first_scale(max_n) + static_cast<std::size_t>(k - 2)];
  a[0] = a[1] = 0;
  return a;
}

std::vector<double> perturbed_stable(const std::vector<double>& v, int max_n) {
  const int n = static_cast<int>(v[0]);
  std::vector<double> a = from_factors(n, v, 1);
  for (int k = 2; k < n; ++k) a[static_cast<std::size_t>(k)] *= v[first_scale(max_n) + static_cast<std::size_t>(k - 2)];
  a[0] = a[1] = 0;
  return a;
}

std::optional<Point> with_parameter(const std::vector<Parameter>& ps, Point p, std::size_t i, const Q& v) {
  if (v < ps[i].lo || v > ps[i].hi) return std::nullopt;
  p.values[i] = v;
  return p;
}

bool equals(const geom::AlgebraicNumber& a, const Q& v) {
  if (a.lo == a.hi) return a.lo == v;
  return a.lo < v && v <= a.hi && a.poly.sign_at(v) == 0;
}

std::optional<std::vector<int>> merged_positive_roots(const geom::Polynomial& p, const geom::Polynomial& q) {
  if (geom::gcd(p, q).degree() > 0) return std::nullopt;
  auto roots = [](const geom::Polynomial& f, const Q& width) {
    return f.degree() <= 0 ? std::vector<std::pair<Q, Q>>{} : geom::isolate_positive_roots(f, width);
  };
  // Without a common factor the roots are distinct: a fine enough width separates them.
  for (Q width = fraction(1, 1 << 10);; width /= 1024) {
    std::vector<std::pair<std::pair<Q, Q>, int>> all;
    for (const auto& r : roots(p, width)) all.push_back({r, 0});
    for (const auto& r : roots(q, width)) all.push_back({r, 1});
    std::sort(all.begin(), all.end());
    bool apart = true;
    for (std::size_t i = 0; i + 1 < all.size(); ++i) apart = apart && all[i].first.second < all[i + 1].first.first;
    if (!apart) continue;
    std::vector<int> labels;
    for (const auto& e : all) labels.push_back(e.second);
    return labels;
  }
}

}  // namespace stabgeom::proofs::builtin
