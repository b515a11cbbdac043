// disc:C,R: |s - C| < R (discrete time when C = 0, R = 1); R > 0. Its Hurwitz image is
// (1 - z)^n P(C + R(1 + z)/(1 - z)), the Moebius map of the disc onto the left half-plane.
#include "geom/gamma/model.hpp"
#include "geom/hurwitz.hpp"

namespace stabgeom::geom::gamma {
namespace {

class Disc final : public ThroughImage {
 public:
  std::string_view name() const override { return "disc"; }
  std::vector<std::string_view> parameters() const override { return {"C", "R"}; }
  std::string invalid(std::span<const Q> p) const override {
    return sgn(p[1]) > 0 ? std::string() : "the disc's radius R must be positive";
  }
  std::string_view condition() const override { return "R > 0"; }
  std::string_view description() const override { return "|s - C| < R"; }
  std::string region_text(std::span<const Q> p) const override {
    const Q& c = p[0];
    const std::string centre = sgn(c) == 0 ? "s" : sgn(c) > 0 ? "s - " + stabgeom::to_string(c) : "s + " + stabgeom::to_string(Q(-c));
    return "|" + centre + "| < " + stabgeom::to_string(p[1]);
  }
  std::string parameter_text(std::span<const Q> p) const override {
    return "x = v^2 > 0, s = " + stabgeom::to_string(p[0]) + " + " + stabgeom::to_string(p[1]) + " (1 + j v) / (1 - j v)";
  }
  // A root of P at C - R would be a root of the image at infinity: the degree drops.
  bool is_stable(const Polynomial& p, std::span<const Q> params) const override {
    const Polynomial h = hurwitz_image(p, params, p.degree());
    return h.degree() == p.degree() && is_hurwitz(h);
  }
  // L^k M^(n - k) with L = (C + R) + (R - C) z and M = 1 - z. Point tests ask thousands of
  // times with one disc and one n: the last basis is kept (per thread).
  Polynomial hurwitz_image(const Polynomial& p, std::span<const Q> params, int n) const override {
    thread_local Q c, r;
    thread_local int degree = -1;
    thread_local std::vector<Polynomial> basis;
    if (degree != n || c != params[0] || r != params[1]) {
      c = params[0], r = params[1], degree = n;
      basis.clear();
      const Polynomial l({c + r, r - c}), m({Q(1), Q(-1)});
      std::vector<Polynomial> m_pow{Polynomial({Q(1)})};
      for (int k = 1; k <= n; ++k) m_pow.push_back(m_pow.back() * m);
      Polynomial l_pow({Q(1)});
      for (int k = 0; k <= n; ++k) basis.push_back(l_pow * m_pow[static_cast<std::size_t>(n - k)]), l_pow = l_pow * l;
    }
    return combine(p, basis, n);
  }
  std::string image_text(std::span<const Q>) const override { return "the disc's Hurwitz image (1 - z)^n P(C + R(1 + z)/(1 - z))"; }
  std::string lost_degree_text(std::span<const Q> p) const override {
    return "P(" + stabgeom::to_string(Q(p[0] - p[1])) + ") = 0 for every point: a root on the circle";
  }
  bool degree_drop_bounds() const override { return true; }
  std::string zero_root_text(std::span<const Q> p) const override { return "a root at s = " + stabgeom::to_string(Q(p[0] + p[1])); }
  std::string infinite_root_text(std::span<const Q> p) const override {
    return "a root at s = " + stabgeom::to_string(Q(p[0] - p[1]));
  }
};

}  // namespace

const RootRegion& disc() {
  static const Disc model;
  return model;
}

}  // namespace stabgeom::geom::gamma
