// Univariate polynomials with exact rational coefficients.
#pragma once

#include <span>
#include <vector>

#include "geom/rational.hpp"

namespace stabgeom::geom {

// a0 + a1 s + ... + an s^n, stored ascending and trimmed: the stored leading coefficient
// is non-zero, so degree() is the true degree. Trailing (leading-power) zeros given to
// the constructor are dropped; the zero polynomial has degree -1 and no coefficients.
class Polynomial {
 public:
  Polynomial() = default;
  explicit Polynomial(std::vector<Q> ascending);
  static Polynomial monomial(const Q& c, int k);

  int degree() const noexcept { return static_cast<int>(c_.size()) - 1; }
  bool is_zero() const noexcept { return c_.empty(); }
  std::span<const Q> coefficients() const noexcept { return c_; }
  // The coefficient of s^k; zero above the degree.
  const Q& operator[](int k) const;
  const Q& leading() const { return c_.back(); }

  Q evaluate(const Q& s) const;
  // The sign of evaluate(s), -1, 0 or 1, without reducing the value.
  int sign_at(const Q& s) const;
  Polynomial derivative() const;
  // p(-s): odd coefficients negated.
  Polynomial reflected() const;

  // Floating view, ascending, one double per coefficient (see to_double).
  std::vector<double> to_doubles() const;

  friend Polynomial operator+(const Polynomial& a, const Polynomial& b);
  friend Polynomial operator-(const Polynomial& a, const Polynomial& b);
  friend Polynomial operator*(const Polynomial& a, const Polynomial& b);
  friend Polynomial operator*(const Q& c, const Polynomial& p);
  friend bool operator==(const Polynomial& a, const Polynomial& b) = default;

 private:
  void trim();
  std::vector<Q> c_;
};

// Division with remainder over Q: a = q b + r, deg r < deg b. Precondition: b non-zero.
void divide(const Polynomial& a, const Polynomial& b, Polynomial& quotient, Polynomial& remainder);
// The monic greatest common divisor (zero only when both are zero).
Polynomial gcd(const Polynomial& a, const Polynomial& b);
// a / b where b divides a exactly (asserted).
Polynomial exact_quotient(const Polynomial& a, const Polynomial& b);
// p / gcd(p, p'): the same roots, each simple. Precondition: p non-zero.
Polynomial square_free_part(const Polynomial& p);

// Parses ascending coefficients, each with parse_rational; `place` names the list and
// coefficient k is reported as "<place> ck" (e.g. "hurwitz coefficient c3").
Polynomial parse_polynomial(std::span<const std::string> ascending, std::string_view place);

// "1 + 2*s - 3/2*s^3", for messages and reports, in the variable `var`.
std::string to_string(const Polynomial& p, std::string_view var = "s");

}  // namespace stabgeom::geom
