// sector:MU: Re s < 0 and |Im s| < MU |Re s|, Γ the rays s = t(-1 ± jMU); MU > 0. Its
// Hurwitz test is of degree 2n, quadratic in P's coefficients (geom::sector_polynomial),
// so it decomposes along its ray instead of through an image.
#include "geom/gamma/model.hpp"
#include "geom/hurwitz.hpp"

namespace stabgeom::geom::gamma {
namespace {

class Sector final : public AlongContour {
 public:
  std::string_view name() const override { return "sector"; }
  std::vector<std::string_view> parameters() const override { return {"MU"}; }
  std::string invalid(std::span<const Q> p) const override {
    return sgn(p[0]) > 0 ? std::string() : "the sector's slope MU must be positive";
  }
  std::string_view condition() const override { return "MU > 0"; }
  std::string_view description() const override { return "|Im s| < MU |Re s|, Re s < 0"; }
  std::string region_text(std::span<const Q> p) const override {
    return "Re s < 0 and |Im s| < " + stabgeom::to_string(p[0]) + " |Re s|";
  }
  std::string parameter_text(std::span<const Q> p) const override {
    return "x = t > 0, s = t (-1 + j " + stabgeom::to_string(p[0]) + ")";
  }
  bool is_stable(const Polynomial& p, std::span<const Q> params) const override { return is_sector_stable(p, params[0]); }
  // On the upper ray s = t w, w = -1 + j mu: P(t w) = R(t) + j t I(t).
  void split(const Polynomial& p, std::span<const Q> params, Polynomial& re, Polynomial& im) const override {
    const Q& mu = params[0];
    std::vector<Q> r, i;
    Q alpha = 1, beta = 0;  // w^k = alpha + j beta
    for (int k = 0; k <= p.degree(); ++k) {
      r.push_back(p[k] * alpha);
      if (k > 0) i.push_back(p[k] * beta);
      const Q next_alpha = -alpha - beta * mu, next_beta = alpha * mu - beta;
      alpha = next_alpha, beta = next_beta;
    }
    re = Polynomial(std::move(r));
    im = Polynomial(std::move(i));
  }
  std::string edge_root_text(std::span<const Q> p) const override {
    return "P(t0 (-1 + j" + stabgeom::to_string(p[0]) + ")) = 0 for every point at some t0 > 0: a root on the sector's edge";
  }
  std::string zero_root_text(std::span<const Q>) const override { return "a root at s = 0 (the sector's vertex)"; }
  std::string infinite_root_text(std::span<const Q>) const override { return "the degree drops (a root at infinity)"; }
};

}  // namespace

const RootRegion& sector() {
  static const Sector model;
  return model;
}

}  // namespace stabgeom::geom::gamma
