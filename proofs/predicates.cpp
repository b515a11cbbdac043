#include "proofs/predicates.hpp"

#include <Eigen/Eigenvalues>
#include <nlopt.hpp>

#include <cmath>

#include "geom/hurwitz.hpp"

namespace stabgeom::proofs {

geom::Polynomial polynomial(const Coefficients& a) { return geom::Polynomial(a); }

bool is_stable(const Coefficients& a) {
  const geom::Polynomial p = polynomial(a);
  return p.degree() == static_cast<int>(a.size()) - 1 && geom::is_hurwitz(p);
}

std::string hurwitz_command(const Coefficients& a) {
  std::string cmd = "stabgeom hurwitz --";
  for (const Q& c : a) cmd += " " + to_string(c);
  return cmd;
}

Witness polynomial_witness(const std::string& what, const Coefficients& a) {
  return {what, geom::to_string(polynomial(a)), hurwitz_command(a)};
}

std::string plane_command(const std::string& command, const Coefficients& a, int i, int j) {
  std::string coeffs;
  for (std::size_t k = 0; k < a.size(); ++k) {
    if (!coeffs.empty()) coeffs += ',';
    coeffs += static_cast<int>(k) == i || static_cast<int>(k) == j ? std::string("_") : to_string(a[k]);
  }
  return "stabgeom " + command + " --plane a" + std::to_string(i) + ",a" + std::to_string(j) + " --coeffs " + coeffs;
}

PlaneRegion plane_region(const Coefficients& a, int i, int j, bool with_convexity) {
  PlaneRegion r;
  r.section = geom::Section::coefficient_plane(a, i, j);
  const geom::ExactRegion region(r.section);
  r.topology = region.topology();
  r.dd = region.decomposition();
  if (with_convexity) {
    r.boundary = region.boundary();
    r.convexity = geom::decide_convexity(r.section, r.dd, r.topology, r.boundary);
  }
  return r;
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

double max_real_part(const std::vector<double>& a) {
  const int n = static_cast<int>(a.size()) - 1;
  if (n < 1 || a.back() == 0) return HUGE_VAL;
  Eigen::MatrixXd c = Eigen::MatrixXd::Zero(n, n);
  for (int i = 1; i < n; ++i) c(i, i - 1) = 1;
  for (int i = 0; i < n; ++i) c(i, n - 1) = -a[static_cast<std::size_t>(i)] / a.back();
  const Eigen::VectorXcd roots = c.eigenvalues();
  double m = -HUGE_VAL;
  for (int i = 0; i < n; ++i) m = std::max(m, roots[i].real());
  return m;
}

double max_real_part(const std::vector<std::complex<double>>& a) {
  const int n = static_cast<int>(a.size()) - 1;
  if (n < 1 || a.back() == 0.0) return HUGE_VAL;
  Eigen::MatrixXcd c = Eigen::MatrixXcd::Zero(n, n);
  for (int i = 1; i < n; ++i) c(i, i - 1) = 1;
  for (int i = 0; i < n; ++i) c(i, n - 1) = -a[static_cast<std::size_t>(i)] / a.back();
  const Eigen::VectorXcd roots = c.eigenvalues();
  double m = -HUGE_VAL;
  for (int i = 0; i < n; ++i) m = std::max(m, roots[i].real());
  return m;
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
  auto margin = [&](double a0, double a1) {
    std::vector<double> c = a;
    c[0] = a0, c[1] = a1;
    return -max_real_part(c);
  };
  double best = -HUGE_VAL, bu = 0.5, bv = 0.5;
  for (int i = 1; i < 16; ++i)
    for (int j = 1; j < 16; ++j) {
      const double m = margin(A * i / 16, B * j / 16);
      if (m > best) best = m, bu = i / 16.0, bv = j / 16.0;
    }
  struct Data {
    decltype(margin)* f;
    double A, B;
  } data{&margin, A, B};
  nlopt::opt local(nlopt::LN_SBPLX, 2);
  local.set_lower_bounds({0.0, 0.0});
  local.set_upper_bounds({1.0, 1.0});
  local.set_max_objective(
      [](unsigned, const double* x, double*, void* d) {
        auto* p = static_cast<Data*>(d);
        return (*p->f)(p->A * x[0], p->B * x[1]);
      },
      &data);
  local.set_maxeval(60);
  local.set_xtol_rel(1e-6);
  std::vector<double> x{bu, bv};
  double f = best;
  try {
    local.optimize(x, f);
  } catch (const std::exception&) {
  }
  return std::max(best, f);
}

std::string describe(const Coefficients& a) {
  std::string out;
  for (std::size_t k = 0; k < a.size(); ++k) out += (k ? ", a" : "a") + std::to_string(k) + " = " + to_string(a[k]);
  return out;
}

}  // namespace stabgeom::proofs
