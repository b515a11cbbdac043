// The contour Γ that bounds the allowed root region, and Γ-stability.
//
// A polynomial is Γ-stable when all of its roots lie inside the region Γ bounds. Γ is a
// concept (after CGAL's traits): RootRegion lists what every root region provides, and
// each model is one file under geom/gamma/ and one line of the registry
// (geom/gamma/registry.cpp), from which --gamma, the claim language's Γ arguments and the
// help texts read their names. The models:
//  - hurwitz:       the open left half-plane, Γ the imaginary axis;
//  - shift:SIGMA:   Re s < -SIGMA (a stability margin), Γ the line s = -SIGMA + jω;
//  - sector:MU:     Re s < 0 and |Im s| < MU |Re s| (damping ratio above 1/sqrt(1 + MU^2)),
//                   Γ the rays s = t(-1 ± jMU), t >= 0; MU > 0;
//  - disc:C,R:      |s - C| < R (discrete time when C = 0, R = 1), Γ the circle
//                   s = C + R(1 - u^2 + 2ju)/(1 + u^2); R > 0.
// Every test is exact. A region is decomposed along its contour (a rational
// parametrisation on which P splits into a real and an imaginary part, as for the axis
// and the sector's ray), or through a Hurwitz image: a polynomial whose coefficients are
// fixed linear combinations of P's and whose Hurwitz stability is P's Γ-stability (the
// shift and the disc), so that a section keeps its affine form.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "geom/polynomial.hpp"

namespace stabgeom::geom {

// What every root region provides; the parameters are exact rationals, in the order of
// parameters(), already accepted by invalid().
class RootRegion {
 public:
  virtual ~RootRegion() = default;
  // Its name in --gamma and in the claim language: "shift".
  virtual std::string_view name() const = 0;
  // Its parameters' names, in order ("SIGMA"; "C", "R"); none for hurwitz.
  virtual std::vector<std::string_view> parameters() const = 0;
  // Why these parameters describe no region ("the disc's radius R must be positive"), or
  // empty when they do; with what they must satisfy, for the error message ("R > 0").
  virtual std::string invalid(std::span<const Q> p) const = 0;
  virtual std::string_view condition() const = 0;
  // The region in words with its parameters' names, for help texts: "Re s < -SIGMA".
  virtual std::string_view description() const = 0;
  // The root region in words, for reports: "Re s < -1/2", "|s| < 1", ...
  virtual std::string region_text(std::span<const Q> p) const = 0;
  // What the D-curve's parameter x means along Γ: "x = omega^2 > 0" for the imaginary
  // axis, "x = t > 0, s = t (-1 + j 2)" on the sector's ray, ...
  virtual std::string parameter_text(std::span<const Q> p) const = 0;
  // All roots of P (of its true degree) inside the region; exact.
  virtual bool is_stable(const Polynomial& p, std::span<const Q> params) const = 0;

  // ---- the D-decomposition (section.cpp) ----
  // How the region's D-decomposition goes: along its contour, or through a Hurwitz image.
  enum class Decomposition { along_contour, hurwitz_image };
  virtual Decomposition decomposition() const = 0;
  // Along the contour: P on Γ's parametrisation as R(x) + j w(x) I(x) with real
  // polynomials R, I (w(x) a fixed non-zero factor), for x > 0.
  virtual void split(const Polynomial& p, std::span<const Q> params, Polynomial& re, Polynomial& im) const = 0;
  // Through the image: the polynomial of degree <= n whose Hurwitz stability at degree n
  // is P's Γ-stability at degree n (n >= deg P), linear in P's coefficients.
  virtual Polynomial hurwitz_image(const Polynomial& p, std::span<const Q> params, int n) const = 0;
  // Where the decomposition's "never stable" texts say the root is: along the contour,
  // "P(jω0) = 0 for every point at some ω0 > 0: a root on the axis"; for an image, what
  // the image is ("P(s - 1/2)") and what a lost degree of the image means.
  virtual std::string edge_root_text(std::span<const Q> params) const = 0;
  virtual std::string image_text(std::span<const Q> params) const = 0;
  virtual std::string lost_degree_text(std::span<const Q> params) const = 0;
  // Whether the points where P's own degree drops bound the region (the disc: a root
  // leaves through infinity, outside the disc), beside those where the image's does.
  virtual bool degree_drop_bounds() const = 0;
  // What the boundary lines of a root at s = 0 and of a dropped degree mean along Γ.
  virtual std::string zero_root_text(std::span<const Q> params) const = 0;
  virtual std::string infinite_root_text(std::span<const Q> params) const = 0;
};

// The registry: every root region, hurwitz first; and the one named so (null for none).
const std::vector<const RootRegion*>& root_regions();
const RootRegion* root_region_named(std::string_view name);
// "hurwitz, shift:SIGMA, sector:MU (MU > 0) or disc:C,R (R > 0)": what --gamma takes.
std::string gamma_usage();
// "hurwitz|shift:SIGMA|sector:MU|disc:C,R": the same for a usage line.
std::string gamma_synopsis();
// "hurwitz (Re s < 0), shift:SIGMA (Re s < -SIGMA), ... or disc:C,R (|s - C| < R)": for help.
std::string gamma_help();

// A root region with its parameters: a value.
class Gamma {
 public:
  Gamma();  // hurwitz
  // Error "bad-gamma" naming `place` and `read` (default: the spec) unless the parameters
  // fit the region (their number, and invalid() empty).
  Gamma(const RootRegion& region, std::vector<Q> params, std::string_view place = "gamma", std::string_view read = {});

  static Gamma hurwitz() { return {}; }
  static Gamma shift(const Q& sigma);
  static Gamma sector(const Q& mu, std::string_view place = "gamma", std::string_view read = {});
  static Gamma disc(const Q& c, const Q& r, std::string_view place = "gamma", std::string_view read = {});

  const RootRegion& region() const { return *region_; }
  std::span<const Q> params() const { return params_; }
  bool is_hurwitz() const noexcept;
  // "hurwitz", "shift:1/2", "sector:2", "disc:0,1": parse_gamma(spec()) == *this.
  std::string spec() const;
  std::string region_text() const { return region_->region_text(params_); }
  std::string parameter_text() const { return region_->parameter_text(params_); }
  friend bool operator==(const Gamma& a, const Gamma& b) { return a.region_ == b.region_ && a.params_ == b.params_; }

 private:
  const RootRegion* region_;
  std::vector<Q> params_;
};

// Reads NAME or NAME:P1,P2,... (a registered region, exact rationals). Throws Error
// "bad-gamma" naming `place` otherwise.
Gamma parse_gamma(std::string_view text, std::string_view place);

// The Hurwitz image of P at degree n (RootRegion::hurwitz_image). Precondition: the region
// decomposes through one.
Polynomial hurwitz_image(const Polynomial& p, const Gamma& gamma, int n);

// Refuses (number-too-large, naming `place`) a Γ whose parameters are so long that at
// `degree` its exact images (P(s - SIGMA), the sector's square) would hold numbers of more
// than kMaxGammaBits bits: bits of the longest parameter x degree.
inline constexpr std::size_t kMaxGammaBits = 1 << 17;
void check_gamma_size(const Gamma& gamma, int degree, std::string_view place);

// All roots of P inside Γ's region, P of its true degree (non-zero constants count as
// stable, as for is_hurwitz). Exact (certified test).
bool is_gamma_stable(const Polynomial& p, const Gamma& gamma);

}  // namespace stabgeom::geom
