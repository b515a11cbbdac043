#include "geom/polynomial.hpp"

#include <algorithm>
#include <string>

#include "geom/detail/homogeneous_sign.hpp"
#include "geom/error.hpp"
#include "geom/stop.hpp"

namespace stabgeom::geom {
namespace {
const Q kZero{0};
}

Polynomial::Polynomial(std::vector<Q> ascending) : c_(std::move(ascending)) {
  for (Q& q : c_) q.canonicalize();  // a defence: GMP assumes reduced fractions
  trim();
}

Polynomial Polynomial::monomial(const Q& c, int k) {
  STABGEOM_DEBUG_CHECK(k >= 0, "a coefficient index is not negative");
  std::vector<Q> v(static_cast<std::size_t>(k) + 1);
  v.back() = c;
  return Polynomial(std::move(v));
}

void Polynomial::trim() {
  while (!c_.empty() && sgn(c_.back()) == 0) c_.pop_back();
}

const Q& Polynomial::operator[](int k) const {
  STABGEOM_DEBUG_CHECK(k >= 0, "a coefficient index is not negative");
  return k <= degree() ? c_[static_cast<std::size_t>(k)] : kZero;
}

namespace {

// The coefficients' numerators over their common denominator D (c_k = m_k / D): pointers
// into `c` when D = 1, else into `scaled`. Returns D.
Z common_numerators(const std::vector<Q>& c, std::vector<Z>& scaled, std::vector<mpz_srcptr>& m) {
  Z d = 1;
  for (const Q& ck : c)
    if (mpz_cmp_ui(mpq_denref(ck.get_mpq_t()), 1) != 0) mpz_lcm(d.get_mpz_t(), d.get_mpz_t(), mpq_denref(ck.get_mpq_t()));
  m.resize(c.size());
  if (d == 1) {
    for (std::size_t k = 0; k < c.size(); ++k) m[k] = mpq_numref(c[k].get_mpq_t());
    return d;
  }
  scaled.resize(c.size());
  for (std::size_t k = 0; k < c.size(); ++k) {
    mpz_divexact(scaled[k].get_mpz_t(), d.get_mpz_t(), mpq_denref(c[k].get_mpq_t()));
    mpz_mul(scaled[k].get_mpz_t(), scaled[k].get_mpz_t(), mpq_numref(c[k].get_mpq_t()));
    m[k] = scaled[k].get_mpz_t();
  }
  return d;
}

}  // namespace

// Horner's rule in integers: with s = p/q, the value is (sum of m_k p^k q^(n-k)) / (D q^n),
// reduced once at the end instead of three times per step, as each of GMP's rational
// operations would (bench/curve_bench, BM_Evaluate).
Q Polynomial::evaluate(const Q& s) const {
  if (c_.empty()) return 0;
  std::vector<Z> scaled;
  std::vector<mpz_srcptr> m;
  const Z d = common_numerators(c_, scaled, m);
  const mpz_srcptr p = mpq_numref(s.get_mpq_t()), q = mpq_denref(s.get_mpq_t());
  Q out;
  Z num, den;
  detail::homogeneous_value(m.data(), m.size(), p, q, num);
  mpz_pow_ui(den.get_mpz_t(), q, static_cast<unsigned long>(degree()));
  den *= d;
  mpz_swap(mpq_numref(out.get_mpq_t()), num.get_mpz_t());
  mpz_swap(mpq_denref(out.get_mpq_t()), den.get_mpz_t());
  out.canonicalize();
  return out;
}

// The sign of the same numerator (the denominator is positive), with no reduction at all.
int Polynomial::sign_at(const Q& s) const {
  if (c_.empty()) return 0;
  std::vector<Z> scaled;
  std::vector<mpz_srcptr> m;
  common_numerators(c_, scaled, m);
  return detail::homogeneous_sign(m.data(), m.size(), mpq_numref(s.get_mpq_t()), mpq_denref(s.get_mpq_t()));
}

Polynomial Polynomial::derivative() const {
  std::vector<Q> d;
  for (std::size_t k = 1; k < c_.size(); ++k) d.push_back(c_[k] * static_cast<unsigned long>(k));
  return Polynomial(std::move(d));
}

Polynomial Polynomial::reflected() const {
  std::vector<Q> r = c_;
  for (std::size_t k = 1; k < r.size(); k += 2) r[k] = -r[k];
  return Polynomial(std::move(r));
}

std::vector<double> Polynomial::to_doubles() const {
  std::vector<double> d;
  d.reserve(c_.size());
  for (const Q& q : c_) d.push_back(to_double(q));
  return d;
}

Polynomial operator+(const Polynomial& a, const Polynomial& b) {
  std::vector<Q> r(std::max(a.c_.size(), b.c_.size()));
  for (std::size_t k = 0; k < r.size(); ++k) {
    if (k < a.c_.size()) r[k] += a.c_[k];
    if (k < b.c_.size()) r[k] += b.c_[k];
  }
  return Polynomial(std::move(r));
}

Polynomial operator-(const Polynomial& a, const Polynomial& b) { return a + Q(-1) * b; }

Polynomial operator*(const Polynomial& a, const Polynomial& b) {
  if (a.is_zero() || b.is_zero()) return {};
  std::vector<Q> r(a.c_.size() + b.c_.size() - 1);
  for (std::size_t i = 0; i < a.c_.size(); ++i) {
    if (b.c_.size() > 16) poll_stop();  // products of high degree: (s + a0)^200
    for (std::size_t j = 0; j < b.c_.size(); ++j) r[i + j] += a.c_[i] * b.c_[j];
  }
  return Polynomial(std::move(r));
}

Polynomial operator*(const Q& c, const Polynomial& p) {
  std::vector<Q> r = p.c_;
  for (Q& q : r) q *= c;
  return Polynomial(std::move(r));
}

void divide(const Polynomial& a, const Polynomial& b, Polynomial& quotient, Polynomial& remainder) {
  STABGEOM_CHECK(!b.is_zero(), "the divisor is not zero");
  std::vector<Q> r(a.coefficients().begin(), a.coefficients().end());
  const int db = b.degree();
  std::vector<Q> q(static_cast<std::size_t>(std::max(0, a.degree() - db + 1)));
  const Q& lb = b.leading();
  for (int k = a.degree(); k >= db; --k) {
    const Q f = r[static_cast<std::size_t>(k)] / lb;
    if (sgn(f) == 0) continue;
    q[static_cast<std::size_t>(k - db)] = f;
    for (int i = 0; i <= db; ++i) r[static_cast<std::size_t>(k - db + i)] -= f * b[i];
  }
  quotient = Polynomial(std::move(q));
  remainder = Polynomial(std::move(r));
}

Polynomial gcd(const Polynomial& a, const Polynomial& b) {
  Polynomial x = a, y = b, q, r;
  while (!y.is_zero()) {
    poll_stop();
    divide(x, y, q, r);
    x = std::move(y);
    y = std::move(r);
  }
  if (x.is_zero()) return x;
  return Q(Q(1) / x.leading()) * x;
}

Polynomial exact_quotient(const Polynomial& a, const Polynomial& b) {
  Polynomial q, r;
  divide(a, b, q, r);
  STABGEOM_CHECK(r.is_zero(), "the division is exact");
  return q;
}

Polynomial square_free_part(const Polynomial& p) { return exact_quotient(p, gcd(p, p.derivative())); }

Polynomial parse_polynomial(std::span<const std::string> ascending, std::string_view place) {
  std::vector<Q> c;
  c.reserve(ascending.size());
  for (std::size_t k = 0; k < ascending.size(); ++k)
    c.push_back(parse_rational(ascending[k],
                               std::string(place) + " c" + std::to_string(k)));
  return Polynomial(std::move(c));
}

std::string to_string(const Polynomial& p, std::string_view var) {
  if (p.is_zero()) return "0";
  std::string out;
  for (int k = 0; k <= p.degree(); ++k) {
    const Q& c = p[k];
    if (sgn(c) == 0) continue;
    const bool neg = sgn(c) < 0;
    const Q a = abs(c);
    if (!out.empty()) out += neg ? " - " : " + ";
    else if (neg) out += "-";
    const bool unit = a == 1 && k > 0;
    if (!unit) out += stabgeom::to_string(a);
    if (k > 0) out += (unit ? "" : "*") + std::string(var) + (k > 1 ? "^" + std::to_string(k) : "");
  }
  return out;
}

}  // namespace stabgeom::geom
