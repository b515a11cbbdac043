// The contour Γ that bounds the allowed root region, and Γ-stability.
//
// A polynomial is Γ-stable when all of its roots lie inside the region Γ bounds:
//  - hurwitz:       the open left half-plane, Γ the imaginary axis;
//  - shift:SIGMA:   Re s < -SIGMA (a stability margin), Γ the line s = -SIGMA + jω;
//  - sector:MU:     Re s < 0 and |Im s| < MU |Re s| (damping ratio above 1/sqrt(1 + MU^2)),
//                   Γ the rays s = t(-1 ± jMU), t >= 0; MU > 0;
//  - disc:C,R:      |s - C| < R (discrete time when C = 0, R = 1), Γ the circle
//                   s = C + R(1 - u^2 + 2ju)/(1 + u^2); R > 0.
// Every test is exact. The shift and the disc reduce to the Hurwitz test of a polynomial
// whose coefficients are fixed linear combinations of P's (hurwitz_image), so a section
// keeps its affine form under them; the sector does not (its Hurwitz test is of degree 2n,
// quadratic in P's coefficients) and has its own D-decomposition along the ray.
#pragma once

#include <string>
#include <string_view>

#include "geom/polynomial.hpp"

namespace stabgeom::geom {

struct Gamma {
  enum class Kind { hurwitz, shift, sector, disc };
  Kind kind = Kind::hurwitz;
  Q a = 0;  // shift: SIGMA; sector: MU; disc: the centre C
  Q b = 0;  // disc: the radius R

  static Gamma hurwitz() { return {}; }
  static Gamma shift(const Q& sigma) { return {Kind::shift, sigma, 0}; }
  // Error "bad-gamma" naming `place` and `read` (default: the spec) unless mu > 0, r > 0.
  static Gamma sector(const Q& mu, std::string_view place = "gamma", std::string_view read = {});
  static Gamma disc(const Q& c, const Q& r, std::string_view place = "gamma", std::string_view read = {});

  bool is_hurwitz() const noexcept { return kind == Kind::hurwitz; }
  // "hurwitz", "shift:1/2", "sector:2", "disc:0,1": parse_gamma(spec()) == *this.
  std::string spec() const;
  // The root region in words, for reports: "Re s < -1/2", "|s| < 1", ...
  std::string region_text() const;
  // What the D-curve's parameter x means along Γ: "x = omega^2 > 0" for the imaginary
  // axis, "x = t > 0, s = t (-1 + j 2)" on the sector's ray, ...
  std::string parameter_text() const;
  friend bool operator==(const Gamma&, const Gamma&) = default;
};

// Reads hurwitz | shift:SIGMA | sector:MU | disc:C,R with exact rationals. Throws Error
// "bad-gamma" naming `place` otherwise.
Gamma parse_gamma(std::string_view text, std::string_view place);

// For shift and disc, the polynomial whose Hurwitz stability at degree `n` is P's
// Γ-stability at degree n: P(s - SIGMA), and (1 - z)^n P(C + R(1 + z)/(1 - z)). Linear in
// P's coefficients. `n` >= deg P (a section's degree). Precondition: not the sector.
Polynomial hurwitz_image(const Polynomial& p, const Gamma& gamma, int n);

// All roots of P inside Γ's region, P of its true degree (non-zero constants count as
// stable, as for is_hurwitz). Exact (certified test).
bool is_gamma_stable(const Polynomial& p, const Gamma& gamma);

}  // namespace stabgeom::geom
