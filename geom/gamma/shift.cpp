// shift:SIGMA: Re s < -SIGMA, a stability margin. Its Hurwitz image is P(s - SIGMA).
#include "geom/gamma/model.hpp"
#include "geom/hurwitz.hpp"

namespace stabgeom::geom::gamma {
namespace {

class Shift final : public ThroughImage {
 public:
  std::string_view name() const override { return "shift"; }
  std::vector<std::string_view> parameters() const override { return {"SIGMA"}; }
  std::string invalid(std::span<const Q>) const override { return {}; }
  std::string_view condition() const override { return {}; }
  std::string_view description() const override { return "Re s < -SIGMA"; }
  std::string region_text(std::span<const Q> p) const override { return "Re s < " + stabgeom::to_string(Q(-p[0])); }
  std::string parameter_text(std::span<const Q> p) const override {
    return "x = omega^2 > 0, s = " + stabgeom::to_string(Q(-p[0])) + " + j omega";
  }
  bool is_stable(const Polynomial& p, std::span<const Q> params) const override {
    return is_hurwitz(hurwitz_image(p, params, p.degree()));
  }
  // (s - SIGMA)^k for the monomials of P; its degree does not depend on n, so the image is
  // taken at P's own degree. Point tests ask thousands of times with one SIGMA and one
  // degree: the last basis is kept (per thread).
  Polynomial hurwitz_image(const Polynomial& p, std::span<const Q> params, int n) const override {
    thread_local Q sigma;
    thread_local std::vector<Polynomial> basis;
    if (sigma != params[0] || static_cast<int>(basis.size()) <= p.degree()) {
      sigma = params[0];
      basis.clear();
      const Polynomial step({Q(-sigma), Q(1)});
      Polynomial power({Q(1)});
      for (int k = 0; k <= p.degree(); ++k) basis.push_back(power), power = power * step;
    }
    return combine(p, basis, n);
  }
  std::string image_text(std::span<const Q> p) const override { return "P(s - " + stabgeom::to_string(p[0]) + ")"; }
  // The image keeps P's leading coefficient: its degree never drops.
  std::string lost_degree_text(std::span<const Q>) const override { return "P(s - SIGMA) lost its degree"; }
  bool degree_drop_bounds() const override { return false; }
  std::string zero_root_text(std::span<const Q> p) const override { return "a root at s = " + stabgeom::to_string(Q(-p[0])); }
  std::string infinite_root_text(std::span<const Q>) const override { return "the degree drops (a root at infinity)"; }
};

}  // namespace

const RootRegion& shift() {
  static const Shift model;
  return model;
}

}  // namespace stabgeom::geom::gamma
