// The floating root-count tests and the certified interval filter.
#include <CGAL/Interval_nt.h>
#include <mpfi.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <optional>
#include <utility>
#include <vector>

#include "geom/companion.hpp"
#include "geom/error.hpp"
#include "geom/hurwitz.hpp"

namespace stabgeom::geom {
namespace {

constexpr int kRowCapacity = kMaxFloatingDegree / 2 + 2;

[[noreturn]] void zero_polynomial() {
  fail("zero-polynomial", "", "", "the zero polynomial has no root count",
       "a polynomial with a non-zero coefficient");
}

[[noreturn]] void too_large(int n) {
  fail("degree-too-large", "", std::to_string(n), "the floating tests take degrees up to " +
       std::to_string(kMaxFloatingDegree), "an exact test (count_roots_fraction_free)");
}

// The non-zero-root part of a double coefficient list: [first, last] with a[first] and
// a[last] the lowest and highest non-zero coefficients.
struct Trimmed {
  const double* a;  // a[0] != 0, a[n] != 0
  int n;
  int zeros;
};

Trimmed trim_doubles(std::span<const double> c) {
  std::size_t hi = c.size();
  while (hi > 0 && c[hi - 1] == 0.0) --hi;
  if (hi == 0) zero_polynomial();
  std::size_t lo = 0;
  while (c[lo] == 0.0) ++lo;
  const int n = static_cast<int>(hi - 1 - lo);
  if (n > kMaxFloatingDegree) too_large(n);
  return {c.data() + lo, n, static_cast<int>(lo)};
}

template <class T>
int sign_of(const T& x) {
  return x > 0 ? 1 : (x < 0 ? -1 : 0);
}

}  // namespace

RootCounts count_roots_floating(std::span<const double> ascending) {
  const Trimmed t = trim_doubles(ascending);
  const int n = t.n;
  if (n == 0) return {0, t.zeros, 0};
  // Two rows, filled only as far as they are used: no allocation, no clearing.
  std::array<double, kRowCapacity> buf0, buf1;
  double* upper = buf0.data();  // row k-1
  double* lower = buf1.data();  // row k
  const int width = n / 2 + 1;
  for (int j = 0; j < width; ++j) {
    upper[j] = t.a[n - 2 * j];
    lower[j] = n - 2 * j - 1 >= 0 ? t.a[n - 2 * j - 1] : 0.0;
  }

  int changes = 0, changes_before_aux = -1, aux_order = 0;
  int prev = sign_of(upper[0]);
  for (int row = 1; row <= n; ++row) {
    if (lower[0] == 0.0) {
      bool all_zero = true;
      for (int j = 1; j < width; ++j) all_zero = all_zero && lower[j] == 0.0;
      if (all_zero) {
        // The row above holds the auxiliary polynomial of order n - row + 1: use its derivative.
        const int order = n - row + 1;
        for (int j = 0; j < width; ++j) lower[j] = upper[j] * (order - 2 * j);
        if (changes_before_aux < 0) {
          changes_before_aux = changes;
          aux_order = order;
        }
      }
      if (lower[0] == 0.0) {
        double scale = 0;
        for (int k = 0; k <= n; ++k) scale = std::fmax(scale, std::fabs(t.a[k]));
        lower[0] = 1e-12 * scale;  // the ε of the textbook rule
      }
    }
    const int s = sign_of(lower[0]);
    changes += s != prev;
    prev = s;
    const double q = upper[0] / lower[0];
    for (int j = 0; j + 1 < width; ++j) upper[j] = upper[j + 1] - q * lower[j + 1];
    upper[width - 1] = 0.0;
    std::swap(upper, lower);
  }
  int axis = 0;
  if (changes_before_aux >= 0) axis = aux_order - 2 * (changes - changes_before_aux);
  return {changes, axis + t.zeros, n - changes - axis};
}

RootCounts count_roots_eigen(std::span<const double> ascending) {
  const Trimmed t = trim_doubles(ascending);
  const int n = t.n;
  if (n == 0) return {0, t.zeros, 0};
  const std::vector<std::complex<double>> roots =
      companion_roots(std::span<const double>(t.a, static_cast<std::size_t>(n) + 1));
  RootCounts r{0, t.zeros, 0};
  for (const auto& z : roots) {
    if (std::fabs(z.real()) <= 1e-8 * (1.0 + std::abs(z))) ++r.axis;
    else if (z.real() > 0) ++r.rhp;
    else ++r.lhp;
  }
  return r;
}

IntervalView::IntervalView(const Polynomial& p) {
  const auto c = p.coefficients();
  lo.resize(c.size());
  hi.resize(c.size());
  usable = p.degree() <= kMaxFloatingDegree;
  for (std::size_t k = 0; k < c.size() && usable; ++k) usable = to_enclosure(c[k], lo[k], hi[k]);
}

namespace {

using Interval = CGAL::Interval_nt<false>;  // needs rounding towards +inf: see the guard below

// What a filter stage is asked: the root counts, or only whether P is Hurwitz. A yes/no
// question can stop at the first first-column entry whose sign certainly differs from the
// one above it: a Hurwitz polynomial has a regular table with one sign down its column,
// so a certain change (or a certain zero) there means "not Hurwitz" whatever the rest of
// the table holds.
enum class Ask { counts, yes_no };

// What a stage found. `undecided`: some first-column sign it needed was not certain.
enum class Found { counts, not_hurwitz, undecided };

// The sign changes down the first column of a regular Routh table kept in two rows of
// some interval type: `sign` is an entry's certain sign (0: not certain), `zero` whether
// it is certainly zero, and `next(upper, lower, live)` overwrites upper[0, live) with the
// row after `lower` (row k has (n - k) / 2 + 1 entries; those beyond are exact zeros).
template <class Row, class Sign, class Zero, class Next>
Found walk_column(int n, Row upper, Row lower, Ask ask, Sign sign, Zero zero, Next next, int& changes) {
  int prev = sign(upper[0]);
  changes = 0;
  for (int row = 1; row <= n; ++row) {
    const int s = sign(lower[0]);
    if (s == 0) return ask == Ask::yes_no && zero(lower[0]) ? Found::not_hurwitz : Found::undecided;
    if (s != prev) {
      if (ask == Ask::yes_no) return Found::not_hurwitz;
      ++changes;
    }
    prev = s;
    next(upper, lower, (n - row - 1) / 2 + 1);
    std::swap(upper, lower);
  }
  return Found::counts;
}

// The regular Routh scheme in double intervals, on the coefficients coeff(0..n)
// (ascending, coeff(0) certainly not zero, n >= 1). `changes` gets the sign changes when
// the whole column is certain. The rows shrink by one entry every second row (the entries
// beyond are exact zeros), so only the live part is computed.
template <class Coeff>
Found routh_interval(Coeff coeff, int n, Ask ask, int& changes) {
  std::array<Interval, kRowCapacity> buf0, buf1;
  Interval* upper = buf0.data();
  Interval* lower = buf1.data();
  const int width = n / 2 + 1;
  for (int j = 0; j < width; ++j) {
    upper[j] = coeff(n - 2 * j);
    lower[j] = n - 2 * j - 1 >= 0 ? coeff(n - 2 * j - 1) : Interval(0);
  }
  auto certain_sign = [](const Interval& x) {
    if (!(std::isfinite(x.inf()) && std::isfinite(x.sup()))) return 0;
    return x.inf() > 0 ? 1 : (x.sup() < 0 ? -1 : 0);
  };
  auto certain_zero = [](const Interval& x) { return x.inf() == 0.0 && x.sup() == 0.0; };
  auto next = [width](Interval* up, const Interval* low, int live) {
    const Interval q = up[0] / low[0];
    for (int j = 0; j < live; ++j) up[j] = up[j + 1] - q * low[j + 1];
    if (live < width) up[live] = Interval(0);  // the one stale entry the next rows read
  };
  return walk_column(n, upper, lower, ask, certain_sign, certain_zero, next, changes);
}

// The Taylor shift b(s) = a(s + d) in intervals, d a power of two (so that d * x is exact
// and only the sums round). Horner's scheme, n (n + 1) / 2 interval additions.
template <class Coeff>
void taylor_shift(Coeff a, int n, double d, Interval* b) {
  for (int k = 0; k <= n; ++k) b[k] = a(k);
  for (int i = 0; i < n; ++i)
    for (int j = n - 1; j >= i; --j) b[j] += d * b[j + 1];
}

// The strip stage, for the tables that break down: roots symmetric about the axis (r and
// -conj(r), both off it) give an exact zero in the first column, which no interval
// decides. Moved by +d and by -d, the same roots are not symmetric any more:
// Q+(s) = P(s + d) has the roots of P with Re > d in its right half-plane, and
// Q-(s) = P(s - d) those with Re > -d. If both tables are certain and count alike, no root
// of P has |Re| <= d: P has that many roots right of the axis, none on it. For a yes/no
// question one shift can settle it: Q+ not Hurwitz means a root with Re >= d; Q- Hurwitz
// means every root has Re < -d. Sound for every d > 0; d only decides how often it works.
template <class Coeff>
Found routh_strip_at(Coeff a, int n, double d, Ask ask, int& changes) {
  std::array<Interval, kMaxFloatingDegree + 1> shifted;
  auto from_shifted = [&](int k) { return shifted[k]; };
  int right_of_plus = 0, right_of_minus = 0;
  taylor_shift(a, n, d, shifted.data());
  const Found plus = routh_interval(from_shifted, n, ask, right_of_plus);
  if (plus == Found::not_hurwitz) return Found::not_hurwitz;  // (yes/no) a root with Re >= d
  if (ask == Ask::counts && plus != Found::counts) return Found::undecided;
  taylor_shift(a, n, -d, shifted.data());
  const Found minus = routh_interval(from_shifted, n, ask, right_of_minus);
  if (minus != Found::counts) return Found::undecided;
  // yes/no: Q- is Hurwitz, every root has Re < -d; counts: both tables certain.
  if (ask == Ask::counts && right_of_plus != right_of_minus) return Found::undecided;
  changes = right_of_minus;
  return Found::counts;
}

// The strip's half-width: d = 2^(e - 6), with 2^e about the roots' geometric mean modulus
// |a0 / an|^(1/n). On hurwitz_bench's set at n = 20 it leaves 1.6 % of the counts to the
// exact test, where 2^(e - 8) left 3.1 % and no strip 6.3 % (a second try at 2^(e - 10)
// decided none of the rest: bench/README.md).
template <class Coeff>
Found routh_strip(Coeff a, int n, Ask ask, int& changes) {
  const double a0 = a(0).sup() > 0 ? a(0).sup() : a(0).inf();  // (0 is not in a(0))
  const double an = a(n).sup();
  int e0 = 0, en = 0;
  (void)std::frexp(a0, &e0);
  (void)std::frexp(an, &en);
  const double d = std::ldexp(1.0, (e0 - en) / n - 6);
  if (!(d > 0.0 && std::isfinite(d))) return Found::undecided;
  return routh_strip_at(a, n, d, ask, changes);
}

// The double-interval stages: the plain table, then the strip.
// `lo` and `hi` enclose the coefficients, ascending; the leading one is not zero.
Found certify_double(std::span<const double> lo, std::span<const double> hi, Ask ask, RootCounts& out) {
  std::size_t first = 0;
  const std::size_t last = lo.size() - 1;
  while (lo[first] == 0.0 && hi[first] == 0.0) ++first;  // exact zeros: roots at s = 0
  const int n = static_cast<int>(last - first);
  const int zeros = static_cast<int>(first);
  if (ask == Ask::yes_no && zeros > 0) return Found::not_hurwitz;
  if (n == 0) {
    out = {0, zeros, 0};
    return Found::counts;
  }
  if (lo[first] <= 0.0 && hi[first] >= 0.0) return Found::undecided;  // a0 may be zero
  CGAL::Protect_FPU_rounding<true> guard;  // Interval_nt<false> assumes upward rounding
  auto coeff = [&](int k) { return Interval(lo[first + k], hi[first + k]); };
  int changes = 0;
  Found found = routh_interval(coeff, n, ask, changes);
  if (found == Found::undecided) found = routh_strip(coeff, n, ask, changes);
  if (found == Found::counts) out = {changes, zeros, n - changes};
  return found;
}

// The second filter stage: the same interval Routh scheme in MPFI at kPreciseBits, from
// enclosures of the exact coefficients (not of their doubles). Double intervals lose
// precision along the table (the dependency in `upper - q * lower`): on hurwitz_bench's
// set they leave 87 % of the polynomials undecided at n = 30 and all at n = 40, and each
// of those costs a fraction-free run (0.37 ms at n = 30, 1.7 ms at n = 40); MPFI decides
// all but 3 % of them. It costs about 55 µs at n = 20, as much as the fraction-free run
// there, and at n = 20 most polynomials the double stage leaves have an exact zero in the
// table (roots symmetric about the axis), which no interval decides: below
// kPreciseFromDegree the stage cannot pay and is skipped (bench/README.md has the numbers).
// The rows live in per-thread MPFI numbers, initialised once: no allocation per test.
constexpr mpfr_prec_t kPreciseBits = 212;  // 4 x double
constexpr int kPreciseFromDegree = 24;

struct PreciseRows {
  std::array<mpfi_t, kRowCapacity> upper, lower;
  mpfi_t q, t;
  PreciseRows() {
    for (auto* row : {&upper, &lower})
      for (auto& x : *row) mpfi_init2(x, kPreciseBits);
    mpfi_init2(q, kPreciseBits);
    mpfi_init2(t, kPreciseBits);
  }
  ~PreciseRows() {
    for (auto* row : {&upper, &lower})
      for (auto& x : *row) mpfi_clear(x);
    mpfi_clear(q);
    mpfi_clear(t);
  }
  PreciseRows(const PreciseRows&) = delete;
  PreciseRows& operator=(const PreciseRows&) = delete;
};

Found routh_precise(const Polynomial& p, Ask ask, RootCounts& out) {
  const auto c = p.coefficients();
  std::size_t first = 0;
  while (c[first] == 0) ++first;  // exact zeros: roots at s = 0
  const int n = static_cast<int>(c.size() - 1 - first);
  if (n < kPreciseFromDegree || n > kMaxFloatingDegree) return Found::undecided;
  if (ask == Ask::yes_no && first > 0) return Found::not_hurwitz;
  thread_local PreciseRows rows;
  mpfi_t* upper = rows.upper.data();
  mpfi_t* lower = rows.lower.data();
  const int width = n / 2 + 1;
  for (int j = 0; j < width; ++j) {
    mpfi_set_q(upper[j], c[first + n - 2 * j].get_mpq_t());
    if (n - 2 * j - 1 >= 0) mpfi_set_q(lower[j], c[first + n - 2 * j - 1].get_mpq_t());
    else mpfi_set_ui(lower[j], 0);
  }
  auto certain_sign = [](const mpfi_t x) {
    if (mpfi_nan_p(x) || mpfi_inf_p(x)) return 0;
    return mpfi_is_strictly_pos(x) ? 1 : (mpfi_is_strictly_neg(x) ? -1 : 0);
  };
  auto certain_zero = [](const mpfi_t x) { return mpfi_is_zero(x) > 0; };
  auto next = [width](mpfi_t* up, mpfi_t* low, int live) {  // (rows: thread_local, not captured)
    mpfi_div(rows.q, up[0], low[0]);
    for (int j = 0; j < live; ++j) {
      mpfi_mul(rows.t, rows.q, low[j + 1]);
      mpfi_sub(up[j], up[j + 1], rows.t);
    }
    if (live < width) mpfi_set_ui(up[live], 0);  // the one stale entry the next rows read
  };
  int changes = 0;
  const Found found = walk_column(n, upper, lower, ask, certain_sign, certain_zero, next, changes);
  if (found == Found::counts) out = {changes, static_cast<int>(first), n - changes};
  return found;
}

}  // namespace

CertifiedCounts count_roots_certified(const Polynomial& p, const IntervalView& view) {
  if (p.is_zero()) zero_polynomial();
  RootCounts r;
  if (view.usable && certify_double(view.lo, view.hi, Ask::counts, r) == Found::counts) return {r, false};
  if (routh_precise(p, Ask::counts, r) == Found::counts) return {r, false};
  return {count_roots_fraction_free(p), true};
}

CertifiedCounts count_roots_certified(const Polynomial& p) {
  if (p.is_zero()) zero_polynomial();
  return count_roots_certified(p, IntervalView(p));
}

namespace {

// A yes/no stage's answer (`r`: its counts when it found them); nullopt when it left the
// question open.
std::optional<bool> verdict_of(Found found, const RootCounts& r) {
  switch (found) {
    case Found::not_hurwitz: return false;
    case Found::counts: return r.is_hurwitz();
    case Found::undecided: return std::nullopt;
  }
  return std::nullopt;
}

}  // namespace

CertifiedVerdict is_hurwitz_certified(const Polynomial& p, const IntervalView& view) {
  if (p.is_zero()) zero_polynomial();
  RootCounts r;
  if (view.usable)
    if (const auto v = verdict_of(certify_double(view.lo, view.hi, Ask::yes_no, r), r)) return {*v, false};
  if (const auto v = verdict_of(routh_precise(p, Ask::yes_no, r), r)) return {*v, false};
  return {count_roots_fraction_free(p).is_hurwitz(), true};
}

AffineHurwitzFilter::AffineHurwitzFilter(const Polynomial& p0, const Polynomial& p1, const Polynomial& p2)
    : degree_(std::max({p0.degree(), p1.degree(), p2.degree()})) {
  usable_ = degree_ >= 0 && degree_ <= kMaxFloatingDegree;
  for (int k = 0; k <= degree_ && usable_; ++k)
    for (const Polynomial* p : {&p0, &p1, &p2}) {
      double lo = 0, hi = 0;
      usable_ = usable_ && to_enclosure((*p)[k], lo, hi);
      enclosures_.push_back(lo);
      enclosures_.push_back(hi);
    }
}

Truth AffineHurwitzFilter::is_hurwitz_at(const Q& k1, const Q& k2) const {
  double k1_lo = 0, k1_hi = 0, k2_lo = 0, k2_hi = 0;
  if (!usable_ || !to_enclosure(k1, k1_lo, k1_hi) || !to_enclosure(k2, k2_lo, k2_hi)) return Truth::unknown;
  std::array<double, kMaxFloatingDegree + 1> lo, hi;
  const std::size_t size = static_cast<std::size_t>(degree_) + 1;
  {
    CGAL::Protect_FPU_rounding<true> guard;
    const Interval x(k1_lo, k1_hi), y(k2_lo, k2_hi);
    const double* e = enclosures_.data();
    for (std::size_t k = 0; k < size; ++k, e += 6) {
      const Interval c = Interval(e[0], e[1]) + x * Interval(e[2], e[3]) + y * Interval(e[4], e[5]);
      if (!(std::isfinite(c.inf()) && std::isfinite(c.sup()))) return Truth::unknown;
      lo[k] = c.inf();
      hi[k] = c.sup();
    }
  }
  // Degree N at the point, certainly; otherwise (or with a zero polynomial) ask exactly.
  if (lo[size - 1] <= 0.0 && hi[size - 1] >= 0.0) return Truth::unknown;
  RootCounts r;
  const std::optional<bool> v = verdict_of(certify_double({lo.data(), size}, {hi.data(), size}, Ask::yes_no, r), r);
  return v ? truth(*v) : Truth::unknown;
}

bool is_hurwitz(const Polynomial& p) { return is_hurwitz_certified(p, IntervalView(p)).hurwitz; }

}  // namespace stabgeom::geom
