#include "proofs/predicates.hpp"

#include <Eigen/Eigenvalues>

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

std::string describe(const Coefficients& a) {
  std::string out;
  for (std::size_t k = 0; k < a.size(); ++k) out += (k ? ", a" : "a") + std::to_string(k) + " = " + to_string(a[k]);
  return out;
}

}  // namespace stabgeom::proofs
