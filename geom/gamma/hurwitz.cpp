// hurwitz: the open left half-plane, Γ the imaginary axis (x = ω²).
#include "geom/gamma/model.hpp"
#include "geom/hurwitz.hpp"

namespace stabgeom::geom::gamma {
namespace {

class Hurwitz final : public AlongContour {
 public:
  std::string_view name() const override { return "hurwitz"; }
  std::vector<std::string_view> parameters() const override { return {}; }
  std::string invalid(std::span<const Q>) const override { return {}; }
  std::string_view condition() const override { return {}; }
  std::string_view description() const override { return "Re s < 0"; }
  std::string region_text(std::span<const Q>) const override { return "Re s < 0"; }
  std::string parameter_text(std::span<const Q>) const override { return "x = omega^2 > 0"; }
  bool is_stable(const Polynomial& p, std::span<const Q>) const override { return is_hurwitz(p); }
  void split(const Polynomial& p, std::span<const Q>, Polynomial& re, Polynomial& im) const override {
    split_on_axis(p, re, im);
  }
  std::string edge_root_text(std::span<const Q>) const override {
    return "P(jω0) = 0 for every point at some ω0 > 0: a root on the axis";
  }
  std::string zero_root_text(std::span<const Q>) const override { return "a root at s = 0"; }
  std::string infinite_root_text(std::span<const Q>) const override { return "the degree drops (a root at infinity)"; }
};

}  // namespace

const RootRegion& hurwitz() {
  static const Hurwitz model;
  return model;
}

}  // namespace stabgeom::geom::gamma
