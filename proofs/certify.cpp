#include "proofs/certify.hpp"

#include <algorithm>
#include <cmath>

#include "geom/error.hpp"

namespace stabgeom::proofs {
namespace {

// The convergents of q's continued fraction, simplest first, q itself last.
std::vector<Q> convergents(const Q& q) {
  std::vector<Q> out;
  Z h_prev = 1, h = 0, k_prev = 0, k = 1;  // h(-1) = 1, h(-2) = 0; k(-1) = 0, k(-2) = 1
  std::swap(h, h_prev);
  std::swap(k, k_prev);
  Q x = q;
  for (int i = 0; i < 200; ++i) {
    Z a;
    mpz_fdiv_q(a.get_mpz_t(), x.get_num_mpz_t(), x.get_den_mpz_t());
    const Z h_next = a * h + h_prev, k_next = a * k + k_prev;
    h_prev = h, h = h_next, k_prev = k, k = k_next;
    Q c(h, k);
    c.canonicalize();
    out.push_back(c);
    const Q frac = x - Q(a);
    if (sgn(frac) == 0) break;
    x = 1 / frac;
  }
  return out;
}

bool admissible(const Parameter& p, const Q& v) {
  return p.lo <= v && v <= p.hi && (!p.integer || v.get_den() == 1);
}

}  // namespace

Q rational_near(const Parameter& par, double v, int bits) {
  Q q;
  if (par.integer) {
    q = Q(static_cast<long>(std::floor(v + 0.5)));
  } else {
    const double w = std::ldexp(std::max(std::fabs(v), to_double(par.hi - par.lo) * 1e-3), -bits);
    q = bits >= 53 ? Q(v) : simplest_between(Q(v - w), Q(v + w));
  }
  return std::clamp(q, par.lo, par.hi);
}

Point rationalise(const Claim& c, const std::vector<double>& values, int bits) {
  Point p;
  for (std::size_t i = 0; i < c.parameters.size(); ++i) {
    const Parameter& par = c.parameters[i];
    p.values.push_back(par.lo == par.hi ? par.lo : rational_near(par, values[i], bits));
  }
  return p;
}

Point shrink(const Claim& c, const Point& start) {
  Point p = start;
  for (bool changed = true; changed;) {
    changed = false;
    for (std::size_t i = 0; i < c.parameters.size(); ++i) {
      const Parameter& par = c.parameters[i];
      if (par.lo == par.hi) continue;
      for (const Q& cand : convergents(p[i])) {
        if (cand == p[i]) break;  // nothing simpler left
        if (!admissible(par, cand)) continue;
        Point q = p;
        q.values[i] = cand;
        bool violated = false;
        try {
          violated = c.evaluate(q).violated();
        } catch (const InternalError&) {
          throw;  // a broken invariant is a bug, never "not violated"
        } catch (const std::exception&) {
          violated = false;  // a degenerate point is not a simpler counterexample
        }
        if (violated) {
          p = q;
          changed = true;
          break;
        }
      }
    }
  }
  return p;
}

}  // namespace stabgeom::proofs
