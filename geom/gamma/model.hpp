// What the root-region models (one file each in this folder) share: the defaults of the
// concept's optional parts, and the helpers of the two ways a region decomposes.
#pragma once

#include <vector>

#include "geom/error.hpp"
#include "geom/gamma.hpp"

namespace stabgeom::geom::gamma {

// A region decomposed along its contour: no Hurwitz image, no image texts.
class AlongContour : public RootRegion {
 public:
  Decomposition decomposition() const override { return Decomposition::along_contour; }
  Polynomial hurwitz_image(const Polynomial&, std::span<const Q>, int) const override {
    STABGEOM_CHECK(false, std::string(name()) + " decomposes along its contour, without a Hurwitz image");
    return {};
  }
  std::string image_text(std::span<const Q>) const override { return {}; }
  std::string lost_degree_text(std::span<const Q>) const override { return {}; }
  bool degree_drop_bounds() const override { return false; }
};

// A region decomposed through its Hurwitz image: the image's own contour is the axis.
class ThroughImage : public RootRegion {
 public:
  Decomposition decomposition() const override { return Decomposition::hurwitz_image; }
  void split(const Polynomial&, std::span<const Q>, Polynomial&, Polynomial&) const override {
    STABGEOM_CHECK(false, std::string(name()) + " decomposes through its Hurwitz image, not along a contour");
  }
  std::string edge_root_text(std::span<const Q>) const override { return {}; }
};

// P(jω) = R(x) + jω I(x), x = ω²: R = c0 - c2 x + c4 x^2 - ..., I = c1 - c3 x + c5 x^2 - ...
void split_on_axis(const Polynomial& p, Polynomial& re, Polynomial& im);

// sum_k p_k basis[k], of degree <= n: an image linear in P's coefficients.
Polynomial combine(const Polynomial& p, const std::vector<Polynomial>& basis, int n);

}  // namespace stabgeom::geom::gamma
