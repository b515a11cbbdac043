#include "geom/rational.hpp"

#include <cfloat>
#include <cmath>
#include <cstdio>
#include <string>

#include "geom/error.hpp"

namespace stabgeom {
namespace {

constexpr std::string_view kForm =
    "an exact rational such as -7, 3/2, 0.125, .5, 1e-3 or 2.5e+4";

bool is_digit(char c) { return c >= '0' && c <= '9'; }

// Length of the run of decimal digits starting at text[i].
std::size_t digit_run(std::string_view text, std::size_t i) {
  std::size_t j = i;
  while (j < text.size() && is_digit(text[j])) ++j;
  return j - i;
}

[[noreturn]] void bad(std::string_view text, std::string_view place, std::string_view why) {
  fail("bad-number", place, text, why, kForm);
}

// The character at text[i] as the user typed it: a whole UTF-8 sequence, never a lone byte,
// named for what it is where it looks like something a number may hold.
std::string unexpected(std::string_view text, std::size_t i) {
  const auto lead = static_cast<unsigned char>(text[i]);
  std::size_t len = lead < 0x80 ? 1 : (lead >> 5) == 0x6 ? 2 : (lead >> 4) == 0xe ? 3 : (lead >> 3) == 0x1e ? 4 : 1;
  if (i + len > text.size()) len = 1;
  for (std::size_t k = 1; k < len; ++k)
    if ((static_cast<unsigned char>(text[i + k]) & 0xc0) != 0x80) len = 1;
  const std::string ch(text.substr(i, len));
  if (ch == "\u2212" || ch == "\u2013" || ch == "\u2014")
    return "unexpected character '" + ch + "' (a dash, not the ASCII minus sign '-')";
  if (len == 1 && lead >= 0x80) {
    char hex[8];
    std::snprintf(hex, sizeof hex, "0x%02X", lead);
    return std::string("unexpected byte ") + hex + " (not UTF-8 text)";
  }
  return "unexpected character '" + ch + "'";
}

Z ten_to(unsigned long e) {
  Z r;
  mpz_ui_pow_ui(r.get_mpz_t(), 10, e);
  return r;
}

}  // namespace

Q parse_rational(std::string_view text, std::string_view place) {
  if (text.empty()) bad(text, place, "empty text is not a number");
  if (text.size() > kMaxNumberLength)
    fail("number-too-large", place, text.substr(0, 40),
         "the number has more than " + std::to_string(kMaxNumberLength) + " characters",
         "a shorter number");

  std::size_t i = 0;
  bool negative = false;
  if (text[i] == '+' || text[i] == '-') negative = text[i++] == '-';

  if (i == text.size()) bad(text, place, "a sign alone is not a number");
  if (!is_digit(text[i]) && text[i] != '.')
    bad(text, place, unexpected(text, i));
  const std::size_t int_len = digit_run(text, i);
  std::string digits(text.substr(i, int_len));
  i += int_len;

  // Fraction of integers: p/q.
  if (i < text.size() && text[i] == '/') {
    if (int_len == 0) bad(text, place, "a fraction needs digits before '/'");
    ++i;
    const std::size_t den_len = digit_run(text, i);
    if (den_len == 0 || i + den_len != text.size())
      bad(text, place, "a fraction needs only digits after '/'");
    Z num(digits, 10), den(std::string(text.substr(i, den_len)), 10);
    if (den == 0) fail("zero-denominator", place, text, "the denominator is zero", "a non-zero denominator");
    Q q(negative ? Z(-num) : num, den);
    q.canonicalize();
    return q;
  }

  // Decimal: digits [. digits] [e [+-] digits].
  std::size_t frac_len = 0;
  if (i < text.size() && text[i] == '.') {
    ++i;
    frac_len = digit_run(text, i);
    digits += text.substr(i, frac_len);
    i += frac_len;
  }
  if (int_len + frac_len == 0) bad(text, place, "no digits");

  long exponent = 0;
  if (i < text.size() && (text[i] == 'e' || text[i] == 'E')) {
    ++i;
    bool exp_negative = false;
    if (i < text.size() && (text[i] == '+' || text[i] == '-')) exp_negative = text[i++] == '-';
    const std::size_t exp_len = digit_run(text, i);
    if (exp_len == 0) bad(text, place, "the exponent has no digits");
    if (exp_len > 7) fail("number-too-large", place, text, "the exponent is too large",
                          "|exponent| <= " + std::to_string(kMaxDecimalExponent));
    exponent = std::stol(std::string(text.substr(i, exp_len)));
    if (exp_negative) exponent = -exponent;
    i += exp_len;
  }
  if (i != text.size()) bad(text, place, unexpected(text, i));

  exponent -= static_cast<long>(frac_len);
  if (exponent > kMaxDecimalExponent || exponent < -kMaxDecimalExponent)
    fail("number-too-large", place, text, "the decimal exponent is out of range",
         "|exponent| <= " + std::to_string(kMaxDecimalExponent));

  Z mantissa(digits, 10);
  if (negative) mantissa = -mantissa;
  Q q = exponent >= 0 ? Q(mantissa * ten_to(static_cast<unsigned long>(exponent)))
                      : Q(mantissa, ten_to(static_cast<unsigned long>(-exponent)));
  q.canonicalize();
  return q;
}

Q simplest_between(const Q& lo, const Q& hi) {
  if (sgn(lo) <= 0 && sgn(hi) >= 0) return Q(0);
  if (sgn(hi) < 0) return Q(-simplest_between(Q(-hi), Q(-lo)));
  // 0 < lo <= hi: the integer part, then the simplest of the reciprocal interval.
  Z fl;
  mpz_fdiv_q(fl.get_mpz_t(), lo.get_num_mpz_t(), lo.get_den_mpz_t());
  if (Q(fl) == lo) return lo;
  if (Q(fl + 1) <= hi) return Q(fl + 1);
  const Q inner = simplest_between(Q(1 / Q(hi - fl)), Q(1 / Q(lo - fl)));
  return Q(fl) + 1 / inner;
}

std::string to_string(const Q& q) { return q.get_str(10); }

double to_double(const Q& q) { return q.get_d(); }

bool to_enclosure(const Q& q, double& lo, double& hi) {
  if (sgn(q) == 0) {
    lo = hi = 0.0;
    return true;
  }
  // mpq_get_d truncates toward zero; |error| < 1 ulp, so one step each way encloses q,
  // provided the value is a normal double well inside the range.
  const double d = q.get_d();
  const double a = std::fabs(d);
  if (!(a >= DBL_MIN * 4) || !(a <= DBL_MAX / 4)) return false;
  if (cmp(q, d) == 0) {  // exactly representable: a point interval
    lo = hi = d;
    return true;
  }
  lo = std::nextafter(d, -HUGE_VAL);
  hi = std::nextafter(d, HUGE_VAL);
  return true;
}

}  // namespace stabgeom
