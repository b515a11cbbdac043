// Internal: faster exact refinement of CGAL's algebraic reals, with the same results.
//
// CGAL's curve analyses refine the x-coordinates of their events (roots of discriminants
// and resultants of degree up to the hundreds at n = 20 ... 30) to hundreds of bits, by
// bisection (internal::Algebraic_real_rep::bisect): one bit per step, and each step the
// sign of the defining polynomial at the midpoint, which CGAL evaluates by Horner's rule
// in rationals, reducing by a gcd after every operation. Two specialisations of CGAL's
// templates for the one kernel stabgeom uses (Gmpz coefficients, Gmpq bounds):
//
// - Polynomial<Gmpz>::sign_at(Gmpq) takes the sign in integers (detail::homogeneous_sign):
//   the same sign.
// - Algebraic_real_rep<Gmpz, Gmpq>::refine() still performs exactly one bisection step,
//   but after kPlainBisections steps on one root it first encloses the root to twice the
//   current bits by quadratic interval refinement (detail::enclose_root), and from then on
//   decides most midpoints by comparing them with that enclosure instead of evaluating.
//   The root is the only one in the isolating interval and a simple one, so the side of
//   the midpoint it lies on is exactly what the sign there would have said: every interval
//   is the one bisection would have produced, bit for bit. A midpoint inside the enclosure
//   is decided by its sign, as before.
//
// An explicit specialisation of a CGAL template must be declared before its first use in
// every translation unit, so this header comes before CGAL's algebraic headers:
// geom/detail/cgal_bridge.hpp includes it first, and the units that include CGAL's kernels
// include it before anything of CGAL's.
#pragma once

#include <CGAL/Gmpq.h>
#include <CGAL/Gmpz.h>
#include <CGAL/Polynomial.h>
#include <CGAL/Algebraic_kernel_d/Algebraic_real_rep.h>

#include <algorithm>
#include <vector>

#include "geom/detail/homogeneous_sign.hpp"

namespace stabgeom::geom::detail {

inline std::vector<mpz_srcptr> coefficient_pointers(const CGAL::Polynomial<CGAL::Gmpz>& p) {
  std::vector<mpz_srcptr> c(static_cast<std::size_t>(p.degree()) + 1);
  for (std::size_t k = 0; k < c.size(); ++k) c[k] = p[static_cast<unsigned>(k)].mpz();
  return c;
}

// Bisections of one root before it is enclosed: most roots are refined a few bits only,
// and enclosing one costs about ten evaluations.
inline constexpr int kPlainBisections = 16;

// What refinement knows about one root between calls. `p` holds the defining polynomial,
// so that its identity stays unique while the memo lives.
struct RefinementMemo {
  CGAL::Polynomial<CGAL::Gmpz> p;
  CGAL::Gmpq lo, hi;       // the enclosure, or the interval last bisected
  bool enclosure = false;  // [lo, hi] encloses the root: p(lo), p(hi) of opposite signs
  int bisections = 0;
};

// The memos of the roots refined lately, per thread. A memo belongs to a root of p with
// isolating interval (low, high) when it names the same polynomial and its interval is
// nested in (low, high) (an enclosure: it holds the root, the only one there) or holds it
// (the last interval bisected: an isolating interval of the same root).
class RefinementMemos {
 public:
  RefinementMemo* find(const CGAL::Polynomial<CGAL::Gmpz>& p, const CGAL::Gmpq& low, const CGAL::Gmpq& high) {
    for (RefinementMemo& m : memos_)
      if (m.p.id() == p.id() && (m.enclosure ? low <= m.lo && m.hi <= high : m.lo <= low && high <= m.hi)) return &m;
    return nullptr;
  }
  void add(RefinementMemo m) {
    if (memos_.size() < kSize) {
      memos_.push_back(std::move(m));
    } else {
      memos_[next_] = std::move(m);
      next_ = (next_ + 1) % kSize;
    }
  }

 private:
  static constexpr std::size_t kSize = 64;
  std::vector<RefinementMemo> memos_;
  std::size_t next_ = 0;
};

inline RefinementMemos& refinement_memos() {
  thread_local RefinementMemos memos;
  return memos;
}

}  // namespace stabgeom::geom::detail

namespace CGAL {

template <>
template <>
inline Sign Polynomial<Gmpz>::sign_at<Gmpq>(const Gmpq& x) const {
  CGAL_precondition(degree() >= 0);
  const auto c = stabgeom::geom::detail::coefficient_pointers(*this);
  const int s = stabgeom::geom::detail::homogeneous_sign(c.data(), c.size(), mpq_numref(x.mpq()), mpq_denref(x.mpq()));
  return s > 0 ? POSITIVE : s < 0 ? NEGATIVE : ZERO;
}

template <>
inline void internal::Algebraic_real_rep<Gmpz, Gmpq>::refine() const {
  namespace d = stabgeom::geom::detail;
  if (is_rational()) return;
  d::RefinementMemos& memos = d::refinement_memos();
  d::RefinementMemo* memo = memos.find(polynomial_, low_, high_);
  if (memo == nullptr || (!memo->enclosure && memo->bisections < d::kPlainBisections)) {
    bisect();
    if (is_rational()) return;
    if (memo == nullptr) {
      memos.add({polynomial_, low_, high_, false, 1});
    } else {
      memo->lo = low_;
      memo->hi = high_;
      ++memo->bisections;
    }
    return;
  }
  Gmpq m = (low_ + high_) / Gmpq(2);  // as bisect() does
  CGAL::simplify(m);
  for (int pass = 0; pass < 2; ++pass) {
    if (memo->enclosure) {
      if (memo->hi < m) {  // the root is below m: p(m) has the sign opposite to p(low)
        high_ = m;
        return;
      }
      if (m < memo->lo) {  // above m: p(m) has the sign of p(low)
        low_ = m;
        return;
      }
      if (pass == 1) break;
    }
    // Enclose the root to twice the bits of the current interval, at least 64 more.
    const Gmpq width = high_ - low_;
    const long scale = static_cast<long>(mpz_sizeinbase(mpq_denref(width.mpq()), 2)) -
                       static_cast<long>(mpz_sizeinbase(mpq_numref(width.mpq()), 2));
    const auto c = d::coefficient_pointers(polynomial_);
    const d::RootEnclosure r = d::enclose_root(c.data(), c.size(), stabgeom::Q(low_.mpq()), stabgeom::Q(high_.mpq()),
                                               sign_at_low_ == POSITIVE ? 1 : -1,
                                               static_cast<unsigned long>(std::max(64L, scale)));
    memo->lo = Gmpq(r.lo.get_mpq_t());
    memo->hi = Gmpq(r.hi.get_mpq_t());
    memo->enclosure = true;
  }
  // m lies in the enclosure: its sign decides, as in plain bisection. Then the enclosure
  // is cut at m, where the sign is now known not to vanish.
  bisect();
  if (is_rational()) return;
  if (memo->lo < low_) memo->lo = low_;
  if (high_ < memo->hi) memo->hi = high_;
}

}  // namespace CGAL
