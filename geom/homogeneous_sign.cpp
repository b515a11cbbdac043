#include "geom/detail/homogeneous_sign.hpp"

#include <algorithm>
#include <vector>

#include "geom/error.hpp"

namespace stabgeom::geom::detail {
namespace {

// b = 2^m: m, else -1.
long power_of_two(mpz_srcptr b) {
  const mp_bitcnt_t m = mpz_scan1(b, 0);
  return mpz_sizeinbase(b, 2) == m + 1 ? static_cast<long>(m) : -1;
}

// sum_k c[k] a^k b^(d-k) into y, by Horner's rule.
void value_horner(const mpz_srcptr* c, std::size_t count, mpz_srcptr a, mpz_srcptr b, Z& y) {
  if (count == 0) {
    y = 0;
    return;
  }
  const std::size_t d = count - 1;
  const long shift = power_of_two(b);
  Z t, bpow(1);
  mpz_set(y.get_mpz_t(), c[d]);
  for (std::size_t k = d; k-- > 0;) {
    mpz_mul(y.get_mpz_t(), y.get_mpz_t(), a);
    if (shift < 0) mpz_mul(bpow.get_mpz_t(), bpow.get_mpz_t(), b);  // b^(d-k)
    if (mpz_sgn(c[k]) == 0) continue;
    if (shift == 0) {
      mpz_add(y.get_mpz_t(), y.get_mpz_t(), c[k]);
    } else if (shift > 0) {
      mpz_mul_2exp(t.get_mpz_t(), c[k], static_cast<mp_bitcnt_t>(shift) * (d - k));
      mpz_add(y.get_mpz_t(), y.get_mpz_t(), t.get_mpz_t());
    } else {
      mpz_addmul(y.get_mpz_t(), c[k], bpow.get_mpz_t());
    }
  }
}

// The same sum times b^(n - count), n the least power of two >= count, by the balanced
// split: padding with zero coefficients above the top multiplies the sum by a power of
// b > 0, which keeps its sign (and, for two points over one b, their ratio).
void value_split(const mpz_srcptr* c, std::size_t count, mpz_srcptr a, mpz_srcptr b, Z& y) {
  if (count == 0) {
    y = 0;
    return;
  }
  std::size_t n = 1;
  while (n < count) n *= 2;
  std::vector<Z> e(n);
  for (std::size_t k = 0; k < count; ++k) mpz_set(e[k].get_mpz_t(), c[k]);
  const long shift = power_of_two(b);
  // e[i] holds E(i, i + s - 1) = sum_j c_(i+j) a^j b^(s-1-j) for the blocks of s
  // coefficients; two neighbours combine as b^s E(left) + a^s E(right).
  Z as(a), bs(b);
  for (std::size_t s = 1; s < n; s *= 2) {
    for (std::size_t i = 0; i < n; i += 2 * s) {
      mpz_ptr left = e[i].get_mpz_t();
      mpz_srcptr right = e[i + s].get_mpz_t();
      if (shift > 0)
        mpz_mul_2exp(left, left, static_cast<mp_bitcnt_t>(shift) * s);
      else if (shift < 0)
        mpz_mul(left, left, bs.get_mpz_t());
      if (mpz_sgn(right) != 0) mpz_addmul(left, right, as.get_mpz_t());
    }
    if (2 * s < n) {
      mpz_mul(as.get_mpz_t(), as.get_mpz_t(), as.get_mpz_t());
      if (shift < 0) mpz_mul(bs.get_mpz_t(), bs.get_mpz_t(), bs.get_mpz_t());
    }
  }
  mpz_swap(y.get_mpz_t(), e[0].get_mpz_t());
}

// The sum times a positive factor that depends on count and b only: one method for all the
// points of a root's enclosure, so that values over one b compare.
using Value = void (*)(const mpz_srcptr*, std::size_t, mpz_srcptr, mpz_srcptr, Z&);
Value method_for(std::size_t count) { return count <= kSplitDegree ? value_horner : value_split; }

}  // namespace

void homogeneous_value(const mpz_srcptr* c, std::size_t count, mpz_srcptr a, mpz_srcptr b, Z& out) {
  value_horner(c, count, a, b, out);
}

int homogeneous_sign_horner(const mpz_srcptr* c, std::size_t count, mpz_srcptr a, mpz_srcptr b) {
  Z y;
  value_horner(c, count, a, b, y);
  return sgn(y);
}

int homogeneous_sign_split(const mpz_srcptr* c, std::size_t count, mpz_srcptr a, mpz_srcptr b) {
  Z y;
  value_split(c, count, a, b, y);
  return sgn(y);
}

int homogeneous_sign(const mpz_srcptr* c, std::size_t count, mpz_srcptr a, mpz_srcptr b) {
  const bool split = count > kSplitDegree && std::max(mpz_sizeinbase(a, 2), mpz_sizeinbase(b, 2)) >= kSplitBits;
  return split ? homogeneous_sign_split(c, count, a, b) : homogeneous_sign_horner(c, count, a, b);
}

RootEnclosure enclose_root(const mpz_srcptr* c, std::size_t count, const Q& lo, const Q& hi, int sign_lo,
                           unsigned long bits) {
  STABGEOM_CHECK(lo < hi && sign_lo != 0, "an isolating interval with a known sign at its left end");
  // Integers over one denominator: lo = A / D, hi = B / D, and after t bits of subdivision
  // D = D0 2^t.
  Z d;
  mpz_lcm(d.get_mpz_t(), lo.get_den_mpz_t(), hi.get_den_mpz_t());
  Z a = lo.get_num() * (d / lo.get_den()), b = hi.get_num() * (d / hi.get_den());
  const Z width0 = b - a;
  unsigned long t = 0;
  const Value value = method_for(count);
  Z va, vb, vx, vy, x, y, num, den, j, lhs, rhs;
  value(c, count, a.get_mpz_t(), d.get_mpz_t(), va);
  value(c, count, b.get_mpz_t(), d.get_mpz_t(), vb);
  STABGEOM_CHECK(sgn(va) == sign_lo && sgn(vb) == -sign_lo, "a sign change across the isolating interval");
  // Done when (B - A) / D <= (width0 / D0) 2^-bits, that is (B - A) 2^bits <= width0 2^t.
  auto wide = [&] {
    mpz_mul_2exp(lhs.get_mpz_t(), Z(b - a).get_mpz_t(), bits);
    mpz_mul_2exp(rhs.get_mpz_t(), width0.get_mpz_t(), t);
    return lhs > rhs;
  };
  unsigned long log_n = 2;  // N = 2^log_n pieces
  while (wide()) {
    // The secant's piece: j = floor(N va / (va - vb)), from the leading bits only.
    mpz_abs(num.get_mpz_t(), va.get_mpz_t());
    mpz_abs(den.get_mpz_t(), vb.get_mpz_t());
    den += num;
    mpz_mul_2exp(num.get_mpz_t(), num.get_mpz_t(), log_n);
    const std::size_t keep = log_n + 64, size = mpz_sizeinbase(den.get_mpz_t(), 2);
    if (size > keep) {
      mpz_fdiv_q_2exp(num.get_mpz_t(), num.get_mpz_t(), size - keep);
      mpz_fdiv_q_2exp(den.get_mpz_t(), den.get_mpz_t(), size - keep);
    }
    mpz_fdiv_q(j.get_mpz_t(), num.get_mpz_t(), den.get_mpz_t());
    Z last;
    mpz_ui_pow_ui(last.get_mpz_t(), 2, log_n);
    last -= 1;
    if (j > last) j = last;
    // The piece [X, Y] over D 2^log_n.
    const Z step = b - a;
    mpz_mul_2exp(x.get_mpz_t(), a.get_mpz_t(), log_n);
    x += j * step;
    y = x + step;
    mpz_mul_2exp(d.get_mpz_t(), d.get_mpz_t(), log_n);
    t += log_n;
    value(c, count, x.get_mpz_t(), d.get_mpz_t(), vx);
    value(c, count, y.get_mpz_t(), d.get_mpz_t(), vy);
    const int sx = sgn(vx), sy = sgn(vy);
    if (sx == 0 || sy == 0) {  // a rational root
      Q r(sx == 0 ? x : y, d);
      r.canonicalize();
      return {r, r};
    }
    if (sx == sign_lo && sy != sign_lo) {  // a hit: N squared
      std::swap(a, x);
      std::swap(b, y);
      std::swap(va, vx);
      std::swap(vb, vy);
      log_n *= 2;
      continue;
    }
    // A miss: keep the side the signs point to, and N = sqrt(N).
    if (sy == sign_lo) {
      std::swap(a, y);
      std::swap(va, vy);
      mpz_mul_2exp(b.get_mpz_t(), b.get_mpz_t(), log_n);
      value(c, count, b.get_mpz_t(), d.get_mpz_t(), vb);
    } else {
      std::swap(b, x);
      std::swap(vb, vx);
      mpz_mul_2exp(a.get_mpz_t(), a.get_mpz_t(), log_n);
      value(c, count, a.get_mpz_t(), d.get_mpz_t(), va);
    }
    log_n = std::max(1ul, log_n / 2);
  }
  Q l(a, d), h(b, d);
  l.canonicalize();
  h.canonicalize();
  return {l, h};
}

}  // namespace stabgeom::geom::detail
