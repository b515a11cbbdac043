#include "proofs/predicates.hpp"

#include "proofs/recheck.hpp"

#include <nlopt.hpp>

#include <algorithm>
#include <cmath>
#include <functional>

#include "geom/companion.hpp"
#include "geom/error.hpp"
#include "geom/hurwitz.hpp"

namespace stabgeom::proofs {

geom::Polynomial polynomial(const Coefficients& a) { return geom::Polynomial(a); }

bool is_stable(const Coefficients& a) {
  const geom::Polynomial p = polynomial(a);
  return p.degree() == static_cast<int>(a.size()) - 1 && geom::is_hurwitz(p);
}

std::string hurwitz_command(const Coefficients& a) { return recheck::hurwitz(a); }

Witness polynomial_witness(const std::string& what, const Coefficients& a) {
  return {what, geom::to_string(polynomial(a)), hurwitz_command(a)};
}

std::string plane_command(const std::string& command, const Coefficients& a, int i, int j) {
  return recheck::plane(command, a, i, j);
}

PlaneRegion plane_region(const Coefficients& a, int i, int j, bool with_convexity) {
  return section_region(geom::Section::coefficient_plane(a, i, j), with_convexity);
}

PlaneRegion section_region(const geom::Section& section, bool with_convexity) {
  PlaneRegion r;
  r.section = section;
  const geom::ExactRegion region(r.section);
  r.topology = region.topology();
  r.dd = region.decomposition();
  if (with_convexity) {
    r.boundary = region.boundary();
    r.convexity = geom::decide_convexity(r.section, r.dd, r.topology, r.boundary);
  }
  return r;
}

void plot_plane(Evaluation& e, const Coefficients& a, int i, int j, bool mark_instance) {
  e.plot = geom::Section::coefficient_plane(a, i, j);
  if (mark_instance)
    e.marks.push_back({"the instance (a" + std::to_string(i) + ", a" + std::to_string(j) + ")",
                       {a[static_cast<std::size_t>(i)], a[static_cast<std::size_t>(j)]}});
}

Witness region_witness(const PlaneRegion& r, const Coefficients& a, int i, int j) {
  if (r.topology.empty) {
    return {"the (a" + std::to_string(i) + ", a" + std::to_string(j) + ") region is empty",
            std::to_string(r.topology.faces) + " faces of the exact arrangement, none stable",
            plane_command("region", a, i, j)};
  }
  Coefficients b = a;
  const auto& w = r.topology.component_witnesses.front();
  b[static_cast<std::size_t>(i)] = w.first;
  b[static_cast<std::size_t>(j)] = w.second;
  return {"a stable point of the (a" + std::to_string(i) + ", a" + std::to_string(j) + ") region",
          "a" + std::to_string(i) + " = " + to_string(w.first) + ", a" + std::to_string(j) + " = " + to_string(w.second),
          hurwitz_command(b)};
}

geom::SelfIntersections plane_self_intersections(const Coefficients& a, int i, int j) {
  const geom::DDecomposition dd = geom::decompose(geom::Section::coefficient_plane(a, i, j));
  return geom::find_self_intersections(geom::as_parametric(dd));
}

geom::Polynomial hermite_biehler(const Coefficients& a, std::size_t first) {
  std::vector<Q> c;
  for (std::size_t k = first, m = 0; k < a.size(); k += 2, ++m) c.push_back(m % 2 == 0 ? a[k] : Q(-a[k]));
  return geom::Polynomial(c);
}

Coefficients p_hat(const Coefficients& a) {
  // The coefficient of s^(2m) is (m + 1) a(2m + 2), of s^(2m + 1) it is (m + 1) a(2m + 3).
  Coefficients h;
  for (std::size_t k = 2; k < a.size(); ++k) h.push_back(Q((k - 2) / 2 + 1) * a[k]);
  return h;
}

namespace {

template <class T>
double max_real_part_of(const std::vector<T>& a) {
  if (a.size() < 2 || a.back() == T(0)) return HUGE_VAL;
  double m = -HUGE_VAL;
  for (const auto& z : geom::companion_roots(a)) m = std::max(m, z.real());
  return m;
}

}  // namespace

double max_real_part(const std::vector<double>& a) { return max_real_part_of(a); }

double max_real_part(const std::vector<std::complex<double>>& a) { return max_real_part_of(a); }

double evaluate(const FloatPoly& p, double x) {
  double v = 0;
  for (std::size_t k = p.size(); k-- > 0;) v = v * x + p[k];
  return v;
}

FloatPoly derivative(const FloatPoly& p) {
  FloatPoly d;
  for (std::size_t k = 1; k < p.size(); ++k) d.push_back(static_cast<double>(k) * p[k]);
  return d;
}

FloatPoly hermite_biehler(const std::vector<double>& a, std::size_t first) {
  FloatPoly p;
  for (std::size_t k = first, m = 0; k < a.size(); k += 2, ++m) p.push_back(m % 2 == 0 ? a[k] : -a[k]);
  return p;
}

namespace {

// Trailing zeros dropped.
FloatPoly trimmed(FloatPoly p) {
  while (!p.empty() && p.back() == 0) p.pop_back();
  return p;
}

// Cauchy's bound on the moduli of the roots (1 for constants).
double root_bound(const FloatPoly& p0) {
  const FloatPoly p = trimmed(p0);
  double b = 1;
  for (std::size_t k = 0; k + 1 < p.size(); ++k) b = std::max(b, 1 + std::abs(p[k] / p.back()));
  return b;
}

std::vector<std::complex<double>> roots_of(const FloatPoly& p0) {
  const FloatPoly p = trimmed(p0);
  return p.size() < 2 ? std::vector<std::complex<double>>() : geom::companion_roots(p);
}

}  // namespace

double min_relative_wronskian(const FloatPoly& f, const FloatPoly& g, bool at_zero) {
  const FloatPoly df = derivative(f), dg = derivative(g);
  const double r = 2 * std::max(root_bound(f), root_bound(g));
  double worst = HUGE_VAL;
  auto at = [&](double x) {
    const double a = evaluate(f, x) * evaluate(dg, x), b = evaluate(df, x) * evaluate(g, x);
    const double scale = std::abs(a) + std::abs(b);
    worst = std::min(worst, scale > 0 ? (a - b) / scale : 0.0);
  };
  if (at_zero) at(0);
  for (int i = 0; i <= 256; ++i) at(r * std::pow(2.0, -24.0 * (256 - i) / 256));  // 2^-24 R ... R
  return worst;
}

namespace {

// The roots of u (label 0) and v (label 1) merged by real part, or minus the worst defect.
double root_pattern_margin(const FloatPoly& u, const FloatPoly& v, bool alternate) {
  std::vector<std::pair<double, int>> merged;
  double largest = 0, defect = 0;
  for (int which = 0; which < 2; ++which)
    for (const auto& z : roots_of(which == 0 ? u : v)) {
      largest = std::max(largest, std::abs(z));
      merged.push_back({z.real(), which});
      defect = std::max(defect, std::abs(z.imag()) / std::max(std::abs(z), 1e-300));
      if (z.real() <= 0) defect = std::max(defect, 1.0);
    }
  if (defect > 1e-9) return -defect;
  std::sort(merged.begin(), merged.end());
  double gap = merged.empty() ? 1.0 : merged.front().first / largest;
  for (std::size_t i = 0; i < merged.size(); ++i) {
    if (alternate && merged[i].second != static_cast<int>(i % 2)) return -1;
    if (i > 0) gap = std::min(gap, (merged[i].first - merged[i - 1].first) / largest);
  }
  return gap;
}

}  // namespace

double interlacing_margin(const FloatPoly& u, const FloatPoly& v) { return root_pattern_margin(u, v, true); }

double real_positive_roots_margin(const FloatPoly& p) { return root_pattern_margin(p, {}, false); }

double best_in_box(const std::function<double(double, double)>& f, double x_lo, double x_hi, double y_lo,
                   double y_hi) {
  if (!(x_lo < x_hi && y_lo < y_hi)) return -HUGE_VAL;
  auto at = [&](double u, double v) { return f(x_lo + (x_hi - x_lo) * u, y_lo + (y_hi - y_lo) * v); };
  // The grid, then a local polish from each of its three best points (a thin region can
  // sit beside the best grid point's basin).
  std::vector<std::pair<double, std::pair<double, double>>> grid;
  for (int i = 1; i < 16; ++i)
    for (int j = 1; j < 16; ++j) grid.push_back({at(i / 16.0, j / 16.0), {i / 16.0, j / 16.0}});
  std::partial_sort(grid.begin(), grid.begin() + 3, grid.end(),
                    [](const auto& a, const auto& b) { return a.first > b.first || (a.first == b.first && a.second < b.second); });
  double best = grid.front().first;
  for (int k = 0; k < 3; ++k) {
    nlopt::opt local(nlopt::LN_SBPLX, 2);
    local.set_lower_bounds({0.0, 0.0});
    local.set_upper_bounds({1.0, 1.0});
    local.set_max_objective(
        [](unsigned, const double* x, double*, void* d) { return (*static_cast<decltype(at)*>(d))(x[0], x[1]); }, &at);
    local.set_maxeval(60);
    local.set_xtol_rel(1e-6);
    local.set_initial_step(1.0 / 32);
    std::vector<double> x{grid[static_cast<std::size_t>(k)].second.first, grid[static_cast<std::size_t>(k)].second.second};
    double value = grid[static_cast<std::size_t>(k)].first;
    try {
      local.optimize(x, value);
    } catch (const InternalError&) {
      throw;
    } catch (const std::exception&) {  // NLopt's roundoff limits: keep the grid's value
    }
    best = std::max(best, value);
  }
  return best;
}

double best_stability_margin_a0a1(const std::vector<double>& a) {
  // The D-curve a0(x) = a2 x - a4 x^2 + ..., a1(x) = a3 x - a5 x^2 + ...: the region lies in
  // the first quadrant below its positive extent.
  auto curve = [&](double x, std::size_t first) {
    double v = 0, p = x;
    for (std::size_t k = first, m = 0; k < a.size(); k += 2, ++m, p *= x) v += (m % 2 == 0 ? 1 : -1) * a[k] * p;
    return v;
  };
  double A = 0, B = 0;
  for (int i = 1; i <= 256; ++i) {
    const double x = std::ldexp(static_cast<double>(i), -5);  // (0, 8]
    const double u = curve(x, 2), v = curve(x, 3);
    if (u > 0 && v > 0) A = std::max(A, u), B = std::max(B, v);
  }
  if (!(A > 0 && B > 0)) A = B = 1;
  return best_in_box(
      [&](double a0, double a1) {
        std::vector<double> c = a;
        c[0] = a0, c[1] = a1;
        return -max_real_part(c);
      },
      0, A, 0, B);
}

std::string describe(const Coefficients& a) {
  std::string out;
  for (std::size_t k = 0; k < a.size(); ++k) out += (k ? ", a" : "a") + std::to_string(k) + " = " + to_string(a[k]);
  return out;
}

std::vector<std::complex<double>> float_roots(const FloatPoly& ascending) { return roots_of(ascending); }

}  // namespace stabgeom::proofs
