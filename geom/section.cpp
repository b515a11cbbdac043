#include "geom/section.hpp"

#include <cassert>

#include "geom/error.hpp"
#include "geom/hurwitz.hpp"
#include "geom/roots.hpp"
#include "geom/stop.hpp"

#include <algorithm>
#include <cmath>

namespace stabgeom::geom {
namespace {

std::optional<Line> line_of(const Q& c0, const Q& c1, const Q& c2) {
  if (sgn(c1) == 0 && sgn(c2) == 0) return std::nullopt;
  return Line{c1, c2, c0};
}

bool has_positive_root(const Polynomial& g) {
  return g.degree() > 0 && !isolate_positive_roots(g, Q(1)).empty();
}

}  // namespace

Section Section::coefficient_plane(std::span<const Q> coefficients, int i, int j) {
  const int n = static_cast<int>(coefficients.size()) - 1;
  if (!(0 <= i && i < j && j <= n))
    fail("bad-plane", "plane", "a" + std::to_string(i) + ",a" + std::to_string(j),
         "the plane must name two different coefficients of the polynomial, lower first",
         "ai,aj with 0 <= i < j <= " + std::to_string(n));
  std::vector<Q> fixed(coefficients.begin(), coefficients.end());
  fixed[static_cast<std::size_t>(i)] = 0;
  fixed[static_cast<std::size_t>(j)] = 0;
  Section s;
  s.p0 = Polynomial(std::move(fixed));
  s.p1 = Polynomial::monomial(Q(1), i);
  s.p2 = Polynomial::monomial(Q(1), j);
  s.k1_name = "a" + std::to_string(i);
  s.k2_name = "a" + std::to_string(j);
  return s;
}

int Section::degree() const { return std::max({p0.degree(), p1.degree(), p2.degree()}); }

Polynomial Section::at(const Q& k1, const Q& k2) const {
  // One pass over the coefficients (no temporary polynomials: point tests call this in bulk).
  const int n = degree();
  std::vector<Q> c(static_cast<std::size_t>(std::max(n + 1, 0)));
  Q t;
  for (int k = 0; k <= n; ++k) {
    Q& out = c[static_cast<std::size_t>(k)];
    out = p0[k];
    if (sgn(p1[k]) != 0 && sgn(k1) != 0) mpq_mul(t.get_mpq_t(), k1.get_mpq_t(), p1[k].get_mpq_t()), out += t;
    if (sgn(p2[k]) != 0 && sgn(k2) != 0) mpq_mul(t.get_mpq_t(), k2.get_mpq_t(), p2[k].get_mpq_t()), out += t;
  }
  return Polynomial(std::move(c));
}

bool Section::is_stable_at(const Q& k1, const Q& k2) const {
  poll_stop();
  const Polynomial p = at(k1, k2);
  if (p.degree() != degree()) return false;
  return is_gamma_stable(p, gamma);
}

StabilityProbe::StabilityProbe(const Section& section) : section_(section) {
  if (section.gamma.is_hurwitz()) filter_.emplace(section.p0, section.p1, section.p2);
}

bool StabilityProbe::is_stable_at(const Q& k1, const Q& k2) const {
  if (filter_)
    if (const std::optional<bool> stable = decided(filter_->is_hurwitz_at(k1, k2))) return *stable;
  return section_.is_stable_at(k1, k2);
}

std::optional<PointQ> DDecomposition::curve_point(const Q& x) const {
  if (!has_curve()) return std::nullopt;
  const Q den = d.evaluate(x);
  if (sgn(den) == 0) return std::nullopt;
  return PointQ{n1.evaluate(x) / den, n2.evaluate(x) / den};
}

namespace {

// The D-decomposition along the contour of Γ (the imaginary axis, the sector's ray).
DDecomposition decompose_along(const Section& s) {
  const RootRegion& region = s.gamma.region();
  const int n = s.degree();
  DDecomposition dd;
  if (n < 0) fail("degenerate-section", "section", "", "all three polynomials are zero", "a non-zero polynomial");
  // p1, p2 must span a plane: otherwise the section is a line, not 2-D.
  {
    const int m = std::max(s.p1.degree(), s.p2.degree());
    bool dependent = true;
    for (int a = 0; a <= m && dependent; ++a)
      for (int b = a + 1; b <= m && dependent; ++b)
        dependent = sgn(s.p1[a] * s.p2[b] - s.p1[b] * s.p2[a]) == 0;
    if (dependent)
      fail("degenerate-section", "section", "", "p1 and p2 are linearly dependent, so the section is not 2-D",
           "linearly independent p1 and p2");
  }

  dd.zero_root = line_of(s.p0[0], s.p1[0], s.p2[0]);
  if (!dd.zero_root && sgn(s.p0[0]) == 0) dd.never_stable = "P(0) = 0 for every point: a root at s = 0";
  dd.infinite_root = line_of(s.p0[n], s.p1[n], s.p2[n]);

  Polynomial re0, im0, re1, im1, re2, im2;
  region.split(s.p0, s.gamma.params(), re0, im0);
  region.split(s.p1, s.gamma.params(), re1, im1);
  region.split(s.p2, s.gamma.params(), re2, im2);
  const Polynomial det = re1 * im2 - re2 * im1;
  const Polynomial m1 = re2 * im0 - re0 * im2;  // k1 * det
  const Polynomial m2 = re0 * im1 - re1 * im0;  // k2 * det

  // Where the system is singular and consistent: all three minors vanish.
  Polynomial g = gcd(gcd(det, m1), m2);
  if (g.is_zero()) {
    // No curve; but where a middle coefficient vanishes at every point, the region is simply
    // empty: a polynomial of degree d > k with a zero coefficient of s^k (0 < k < d) is not
    // stable, and the points where the degree drops to k or below lie on a line.
    for (int k = 1; k < n; ++k)
      if (sgn(s.p0[k]) == 0 && sgn(s.p1[k]) == 0 && sgn(s.p2[k]) == 0) {
        dd.never_stable = "the coefficient of s^" + std::to_string(k) + " is 0 for every point: no polynomial of degree above " +
                          std::to_string(k) + " with it is stable";
        return dd;
      }
  }
  if (g.is_zero())
    fail("degenerate-section", "section", "",
         "the crossing system is singular at every frequency, so the boundary is not a curve",
         "a section whose D-decomposition is a curve or finitely many lines");
  if (!det.is_zero()) {
    dd.d = exact_quotient(det, g);
    dd.n1 = exact_quotient(m1, g);
    dd.n2 = exact_quotient(m2, g);
  }
  if (g.degree() > 0) {
    // Lines from the real row where (re1, re2) does not vanish, else from the imaginary row.
    const Polynomial g_im = gcd(gcd(g, re1), re2);
    const Polynomial g_re = exact_quotient(g, g_im);
    if (g_re.degree() > 0) dd.singular.push_back({g_re, re0, re1, re2});
    if (g_im.degree() > 0) {
      const Polynomial g_zero = gcd(gcd(g_im, im1), im2);  // the whole matrix vanishes
      const Polynomial g_line = exact_quotient(g_im, g_zero);
      if (g_line.degree() > 0) dd.singular.push_back({g_line, im0, im1, im2});
      if (g_zero.degree() > 0 && has_positive_root(gcd(gcd(g_zero, re0), im0)))
        dd.never_stable = region.edge_root_text(s.gamma.params());
    }
  }
  return dd;
}

}  // namespace

DDecomposition decompose(const Section& s) {
  const RootRegion& region = s.gamma.region();
  if (region.decomposition() == RootRegion::Decomposition::along_contour) return decompose_along(s);
  // The Hurwitz image, whose Hurwitz region is the section's Γ-region.
  const int n = s.degree();
  if (n < 0) fail("degenerate-section", "section", "", "all three polynomials are zero", "a non-zero polynomial");
  Section image = s;
  image.gamma = Gamma::hurwitz();
  image.p0 = hurwitz_image(s.p0, s.gamma, n);
  image.p1 = hurwitz_image(s.p1, s.gamma, n);
  image.p2 = hurwitz_image(s.p2, s.gamma, n);
  if (image.degree() < n) {
    DDecomposition dd;
    dd.never_stable = region.lost_degree_text(s.gamma.params());
    return dd;
  }
  DDecomposition dd = decompose_along(image);
  if (dd.never_stable) dd.never_stable = "in " + region.image_text(s.gamma.params()) + ": " + *dd.never_stable;
  if (region.degree_drop_bounds()) dd.degree_drop = line_of(s.p0[n], s.p1[n], s.p2[n]);
  return dd;
}

std::pair<Polynomial, Polynomial> curve_velocity(const DDecomposition& dd) {
  return {dd.n1.derivative() * dd.d - dd.n1 * dd.d.derivative(), dd.n2.derivative() * dd.d - dd.n2 * dd.d.derivative()};
}

std::vector<std::pair<Q, Q>> critical_frequencies(const DDecomposition& dd, const Q& width) {
  std::vector<std::pair<Q, Q>> out;
  if (!dd.has_curve()) return out;
  const auto [t1, t2] = curve_velocity(dd);
  for (const Polynomial* p : {&dd.d, &dd.n1, &dd.n2, &t1, &t2})
    if (p->degree() > 0)
      for (const auto& r : isolate_positive_roots(*p, width)) out.push_back(r);
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<CurveBranch> sample_dcurve(const DDecomposition& dd, const SamplingOptions& options) {
  std::vector<CurveBranch> branches;
  if (!dd.has_curve()) return branches;
  const auto critical = critical_frequencies(dd, fraction(1, 1 << 20));
  Q x_hi = 1;
  for (const auto& c : critical) x_hi = std::max(x_hi, Q(2 * c.second));
  const auto poles = isolate_positive_roots(dd.d, fraction(1, 1 << 20));

  // Initial abscissae: the interval ends of the critical points and a uniform grid.
  std::vector<Q> xs;
  for (int k = 1; k <= 32; ++k) xs.push_back(x_hi * fraction(k, 32));
  for (const auto& c : critical) {
    xs.push_back(c.first);
    xs.push_back(c.second);
  }
  // Near x = 0 the curve starts at its x = 0 limit (on the zero-root line when defined).
  for (int k = 1; k <= 10; ++k) xs.push_back(Q(x_hi / (Z(1) << (4 * k))));
  // Towards x = inf the curve runs off (clipped below) or, along a circle, ends at a point.
  for (int k = 1; k <= 10; ++k) xs.push_back(Q(x_hi * (Z(1) << (4 * k))));
  std::sort(xs.begin(), xs.end());
  xs.erase(std::unique(xs.begin(), xs.end()), xs.end());
  xs.erase(std::remove_if(xs.begin(), xs.end(), [](const Q& x) { return sgn(x) <= 0; }), xs.end());

  auto in_pole = [&](const Q& x) {
    for (const auto& p : poles)
      if (p.first <= x && x <= p.second) return true;
    return false;
  };
  auto usable = [&](const std::optional<PointQ>& p) {
    return p && std::fabs(to_double(p->first)) <= options.clip && std::fabs(to_double(p->second)) <= options.clip;
  };

  // Points and branch breaks in x order.
  struct Sample {
    Q x;
    PointQ p;
  };
  std::vector<std::vector<Sample>> raw(1);
  for (const Q& x : xs) {
    const auto p = in_pole(x) ? std::nullopt : dd.curve_point(x);
    if (!usable(p)) {
      if (!raw.back().empty()) raw.emplace_back();
      continue;
    }
    // A pole between two consecutive samples breaks the branch too.
    if (!raw.back().empty()) {
      const Q& prev = raw.back().back().x;
      for (const auto& pole : poles)
        if (prev < pole.second && pole.first < x) {
          raw.emplace_back();
          break;
        }
    }
    raw.back().push_back({x, *p});
  }

  auto diag = [&] {
    double x0 = HUGE_VAL, x1 = -HUGE_VAL, y0 = HUGE_VAL, y1 = -HUGE_VAL;
    for (const auto& b : raw)
      for (const auto& s : b) {
        const double u = to_double(s.p.first), v = to_double(s.p.second);
        x0 = std::min(x0, u), x1 = std::max(x1, u), y0 = std::min(y0, v), y1 = std::max(y1, v);
      }
    return x0 <= x1 ? std::hypot(x1 - x0, y1 - y0) : 1.0;
  };
  std::size_t total = 0;
  for (const auto& b : raw) total += b.size();
  const bool scaled = options.scale_k1 > 0 && options.scale_k2 > 0;
  const double sx = scaled ? options.scale_k1 : 1, sy = scaled ? options.scale_k2 : 1;
  const double tol = scaled ? options.tolerance
                            : options.tolerance *
                                  (options.reference_size > 0 ? options.reference_size : std::max(diag(), 1e-300));
  // Whether three points lie beyond one edge of the window (then the piece is not seen).
  auto unseen = [&](double ax, double ay, double bx, double by, double mx, double my) {
    if (!scaled) return false;
    const auto& w = options.window;
    return (ax < w[0] && bx < w[0] && mx < w[0]) || (ax > w[1] && bx > w[1] && mx > w[1]) ||
           (ay < w[2] && by < w[2] && my < w[2]) || (ay > w[3] && by > w[3] && my > w[3]);
  };
  bool refined = true;
  while (refined && total < static_cast<std::size_t>(options.max_points)) {
    refined = false;
    for (auto& b : raw) {
      std::vector<Sample> next;
      for (std::size_t i = 0; i < b.size(); ++i) {
        next.push_back(b[i]);
        if (i + 1 == b.size() || total >= static_cast<std::size_t>(options.max_points)) continue;
        const Q xm = (b[i].x + b[i + 1].x) / 2;
        const auto pm = in_pole(xm) ? std::nullopt : dd.curve_point(xm);
        if (!usable(pm)) continue;
        const double ax0 = to_double(b[i].p.first), ay0 = to_double(b[i].p.second);
        const double bx0 = to_double(b[i + 1].p.first), by0 = to_double(b[i + 1].p.second);
        const double mx0 = to_double(pm->first), my0 = to_double(pm->second);
        if (unseen(ax0, ay0, bx0, by0, mx0, my0)) continue;
        const double ax = ax0 * sx, ay = ay0 * sy, bx = bx0 * sx, by = by0 * sy, mx = mx0 * sx, my = my0 * sy;
        const double len = std::hypot(bx - ax, by - ay);
        const double dev = len > 0 ? std::fabs((bx - ax) * (my - ay) - (by - ay) * (mx - ax)) / len
                                   : std::hypot(mx - ax, my - ay);
        if (dev > tol || len > 50 * tol) {
          next.push_back({xm, *pm});
          ++total;
          refined = true;
        }
      }
      b = std::move(next);
    }
  }
  for (auto& b : raw) {
    if (b.size() < 2) continue;
    CurveBranch out;
    for (auto& s : b) {
      out.x.push_back(s.x);
      out.points.push_back(s.p);
    }
    branches.push_back(std::move(out));
  }
  return branches;
}

}  // namespace stabgeom::geom
