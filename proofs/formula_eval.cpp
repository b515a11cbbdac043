// The claim language's exact and floating evaluators (formula_eval.hpp).
#include "proofs/formula_eval.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>

#include "geom/curve.hpp"
#include "geom/error.hpp"
#include "geom/hurwitz.hpp"
#include "geom/region.hpp"
#include "geom/roots.hpp"
#include "geom/stop.hpp"

namespace stabgeom::proofs::formula {
namespace {

using K = Node::Kind;
using B = BuiltinId;

// Exact values stay below this many bits (an "absurd size" guard: a^256 nested twice).
constexpr std::size_t kMaxBits = 1 << 16;
// Bounds that keep every evaluation cheap (no claim needs more; a file that asks for more
// has an undecided point, not a hang).
constexpr long kMaxPower = 256, kMaxPolynomialDegree = 256, kMaxSumTerms = 256;

const Q& bounded(const Q& q) {
  if (mpz_sizeinbase(q.get_num_mpz_t(), 2) > kMaxBits || mpz_sizeinbase(q.get_den_mpz_t(), 2) > kMaxBits)
    fail("number-too-large", "claim file", "", "an expression's exact value exceeds 65536 bits at this point", "");
  return q;
}

template <class T>
void trim(std::vector<T>& p) {
  while (!p.empty() && p.back() == T(0)) p.pop_back();
}

template <class T>
std::vector<T> add(std::vector<T> a, const std::vector<T>& b, int sign) {
  if (a.size() < b.size()) a.resize(b.size(), T(0));
  for (std::size_t k = 0; k < b.size(); ++k) a[k] = sign > 0 ? T(a[k] + b[k]) : T(a[k] - b[k]);
  trim(a);
  return a;
}

template <class T>
std::vector<T> multiply(const std::vector<T>& a, const std::vector<T>& b) {
  if (a.empty() || b.empty()) return {};
  if (static_cast<long>(a.size() + b.size()) > kMaxPolynomialDegree) {
    // The exact path refuses; the floating one (a search's margin) has no view.
    if constexpr (std::is_same_v<T, Q>) fail("number-too-large", "claim file", "", "a polynomial of degree above 256", "smaller degrees");
    else return {std::numeric_limits<double>::quiet_NaN()};
  }
  std::vector<T> c(a.size() + b.size() - 1, T(0));
  for (std::size_t i = 0; i < a.size(); ++i) {
    if constexpr (std::is_same_v<T, Q>) poll_stop();
    for (std::size_t j = 0; j < b.size(); ++j) {
      c[i + j] += a[i] * b[j];
      if constexpr (std::is_same_v<T, Q>) bounded(c[i + j]);
    }
  }
  trim(c);
  return c;
}

template <class T>
std::vector<T> power(const std::vector<T>& a, long k) {
  std::vector<T> r = {T(1)};
  for (long i = 0; i < k; ++i) r = multiply(r, a);
  return r;
}

// p(q): Horner in polynomials.
template <class T>
std::vector<T> compose(const std::vector<T>& p, const std::vector<T>& q) {
  std::vector<T> r;
  for (std::size_t k = p.size(); k-- > 0;) r = add(multiply(r, q), std::vector<T>{p[k]}, 1);
  return r;
}

template <class T>
std::vector<T> derivative(const std::vector<T>& p) {
  std::vector<T> d;
  for (std::size_t k = 1; k < p.size(); ++k) d.push_back(T(static_cast<long>(k)) * p[k]);
  trim(d);
  return d;
}

template <class T>
T value_at(const std::vector<T>& p, const T& x) {
  T v = 0;
  for (std::size_t k = p.size(); k-- > 0;) {
    v = v * x + p[k];
    if constexpr (std::is_same_v<T, Q>) bounded(v);
  }
  return v;
}

// The Möbius image (w - 1)^n P((w + 1)/(w - 1)): its roots w = (z + 1)/(z - 1) lie in the
// open left half-plane iff the roots z of P lie in the open unit disc, and its degree drops
// below n iff P has the root z = 1.
template <class T>
std::vector<T> moebius(const std::vector<T>& a) {
  const std::size_t n = a.empty() ? 0 : a.size() - 1;
  std::vector<T> r;
  for (std::size_t k = 0; k < a.size(); ++k)
    r = add(r, multiply(std::vector<T>{a[k]}, multiply(power(std::vector<T>{T(1), T(1)}, static_cast<long>(k)),
                                                       power(std::vector<T>{T(-1), T(1)}, static_cast<long>(n - k)))),
            1);
  return r;
}

[[noreturn]] void degenerate(const std::string& what) {
  fail("degenerate-polynomial", "claim file", what, "the polynomial vanishes identically at this point", "");
}

const Node& let_tree(const Scope& s, const Node& n) { return s.lets[n.slot].tree; }

using TopLevel = OutsideSums;

// deg p distinct real roots (Sturm, below the Cauchy bound): all real, none repeated.
bool real_simple(const geom::Polynomial& p) {
  if (p.degree() <= 0) return true;
  const Q b = geom::cauchy_bound(p);
  return geom::count_real_roots(p, -b, b) == p.degree();
}

// The sign of q at each real root of p, in increasing order. Precondition: p non-zero with
// simple roots, q without a root in common with p (so no sign is 0).
std::vector<int> signs_at_roots(const geom::Polynomial& p, const geom::Polynomial& q) {
  std::vector<int> out;
  if (p.degree() <= 0) return out;
  const Q b = geom::cauchy_bound(p);
  for (auto [lo, hi] : geom::isolate_real_roots(p, -b, b, fraction(1, 1 << 10))) {
    // Halve p's interval (lo, hi] until q has no root in it: then q(root) has q(hi)'s sign.
    while (lo != hi && geom::has_root_in(q, lo, hi)) {
      const Q mid = (lo + hi) / 2;
      if (p.sign_at(mid) == 0) lo = hi = mid;
      else if (geom::has_root_in(p, lo, mid)) hi = mid;
      else lo = mid;
    }
    out.push_back(q.sign_at(hi));
  }
  return out;
}

}  // namespace

Exact::Exact(const Scope& scope, const Plane& plane, const Instance& instance, const std::vector<Q>& point)
    : scope_(scope), plane_(plane), instance_(instance), point_(point) {}

void Exact::witness(Witness w) {
  for (const auto& x : witnesses_)
    if (x.what == w.what) return;
  witnesses_.push_back(std::move(w));
}

long Exact::integer(const Node& n) {
  const Enclosure e = scalar(n);
  if (!e.exact()) throw Undecided{};
  if (e.lo.get_den() != 1 || !e.lo.get_num().fits_slong_p())
    fail("bad-claim-file", "claim file", stabgeom::to_string(e.lo), "an index or exponent that is not an integer here", "an integer");
  return e.lo.get_num().get_si();
}

Exact::Enclosure Exact::scalar(const Node& n) {
  auto exact = [](Q q) { return Enclosure{q, q}; };
  switch (n.kind) {
    case K::number: return exact(n.value);
    case K::name:
      switch (n.ref) {
        case Ref::parameter: return exact(point_[instance_.scalars[n.slot]]);
        case Ref::family: return exact(Q(instance_.families[n.slot]));
        case Ref::bound: return exact(Q(bound_[n.slot]));
        case Ref::let: {
          TopLevel top(bound_);
          return scalar(let_tree(scope_, n));
        }
        default: break;
      }
      break;
    case K::index: {
      const long k = integer(n.args[0]);
      const Instance::Span& span = instance_.indexed[n.slot];
      const std::optional<std::size_t> at = span.at(k);
      if (!at)
        fail("bad-claim-file", "claim file", n.name + "[" + std::to_string(k) + "]", "an index outside the parameter's indices",
             std::to_string(span.lo) + " <= k <= " + std::to_string(span.hi) + (instance_.label.empty() ? "" : " at " + instance_.label));
      return exact(point_[*at]);
    }
    case K::neg: {
      const Enclosure a = scalar(n.args[0]);
      return {-a.hi, -a.lo};
    }
    case K::add: case K::sub: {
      const Enclosure a = scalar(n.args[0]), b = scalar(n.args[1]);
      if (n.kind == K::add) return {a.lo + b.lo, a.hi + b.hi};
      return {a.lo - b.hi, a.hi - b.lo};
    }
    case K::mul: case K::div: {
      const Enclosure a = scalar(n.args[0]), b = scalar(n.args[1]);
      if (n.kind == K::div && b.lo <= 0 && b.hi >= 0) {
        if (b.exact()) fail("division-by-zero", "claim file", print(n.args[1]), "a denominator vanishes at this point", "");
        throw Undecided{};
      }
      if (a.exact() && b.exact()) return exact(bounded(n.kind == K::mul ? Q(a.lo * b.lo) : Q(a.lo / b.lo)));
      std::vector<Q> c;
      for (const Q& x : {a.lo, a.hi})
        for (const Q& y : {b.lo, b.hi}) c.push_back(bounded(n.kind == K::mul ? Q(x * y) : Q(x / y)));
      return {*std::min_element(c.begin(), c.end()), *std::max_element(c.begin(), c.end())};
    }
    case K::pow: {
      const Enclosure a = scalar(n.args[0]);
      const long k = integer(n.args[1]);
      if (std::labs(k) > kMaxPower) fail("number-too-large", "claim file", std::to_string(k), "an exponent beyond 256", "|k| <= 256");
      if (!a.exact()) throw Undecided{};
      Q base = a.lo, r = 1;
      if (k < 0) {
        if (base == 0) fail("division-by-zero", "claim file", print(n.args[0]), "a denominator vanishes at this point", "");
        base = 1 / base;
      }
      for (long i = 0; i < std::labs(k); ++i) r = bounded(r * base);
      return exact(r);
    }
    case K::call: return call_scalar(n);
    default: break;
  }
  fail("bad-claim-file", "claim file", print(n), "not a scalar", "");  // unreachable after resolve
}

Exact::Enclosure Exact::call_scalar(const Node& n) {
  auto exact = [](Q q) { return Enclosure{q, q}; };
  if (n.ref == Ref::polynomial) {  // P(x) at a scalar x
    const Enclosure x = scalar(n.args[0]);
    if (!x.exact()) throw Undecided{};
    return exact(value_at(polynomial_of_slot(n.slot), x.lo));
  }
  switch (n.builtin) {
    case B::sum: case B::prod: break;
    case B::coeff: {
      const std::vector<Q> p = polynomial(n.args[0]);
      const long k = integer(n.args[1]);
      if (k < 0) fail("bad-claim-file", "claim file", std::to_string(k), "coeff of a negative power", "k >= 0");
      return exact(k < static_cast<long>(p.size()) ? p[static_cast<std::size_t>(k)] : Q(0));
    }
    case B::floor: {
      const Enclosure x = scalar(n.args[0]);
      if (!x.exact()) throw Undecided{};
      mpz_class f;
      mpz_fdiv_q(f.get_mpz_t(), x.lo.get_num_mpz_t(), x.lo.get_den_mpz_t());
      return exact(Q(f));
    }
    case B::degree: return exact(Q(static_cast<long>(polynomial(n.args[0]).size()) - 1));
    case B::rhp_roots: case B::axis_roots: case B::lhp_roots: {
      const std::vector<Q> p = polynomial(n.args[0]);
      if (p.empty()) degenerate(print(n.args[0]));
      const geom::RootCounts c = geom::count_roots_certified(geom::Polynomial(p)).counts;
      witness(polynomial_witness(print(n.args[0]) + " at the point", p));
      return exact(Q(n.builtin == B::rhp_roots ? c.rhp : n.builtin == B::axis_roots ? c.axis : c.lhp));
    }
    case B::region_components: case B::curve_self_intersections: case B::curve_cusps:
    case B::sup_k1: case B::inf_k1: case B::sup_k2: case B::inf_k2:
      if (const auto v = region_number(n)) return *v;
      throw Undecided{};
    case B::none: case B::stable: case B::schur_stable: case B::sector_stable: case B::shifted_stable:
    case B::real_simple_roots: case B::interlaced: case B::diff: case B::all: case B::any:
    case B::region_empty: case B::region_convex: case B::region_bounded:
      fail("bad-claim-file", "claim file", print(n), "not a scalar", "");  // unreachable after resolve
  }
  {
    const bool sum = n.builtin == B::sum;
    const long lo = integer(n.args[2]), hi = integer(n.args[3]);
    if (hi - lo >= kMaxSumTerms) fail("number-too-large", "claim file", print(n), "a sum or product of more than 256 terms", "");
    Enclosure total = exact(Q(sum ? 0 : 1));
    bound_.push_back(0);
    for (long k = lo; k <= hi; ++k) {
      bound_.back() = k;
      const Enclosure t = scalar(n.args[0]);
      if (sum) {
        total = {total.lo + t.lo, total.hi + t.hi};
        continue;
      }
      if (!t.exact() || !total.exact()) throw Undecided{};
      total = exact(bounded(total.lo * t.lo));
    }
    bound_.pop_back();
    return total;
  }
}

std::vector<Q> Exact::polynomial_of_slot(std::size_t slot) {
  if (const auto it = polynomials_.find(slot); it != polynomials_.end()) return it->second;
  TopLevel top(bound_);
  std::vector<Q> p = polynomial(scope_.polynomials[slot].tree);
  polynomials_[slot] = p;
  return p;
}

std::optional<Q> Exact::exact_scalar(const Node& n) {
  try {
    const Enclosure e = scalar(n);
    if (e.exact()) return e.lo;
  } catch (const Undecided&) {
  }
  return std::nullopt;
}

std::vector<Q> Exact::polynomial(const Node& n) {
  if (n.type != Type::polynomial) {
    const Enclosure e = scalar(n);
    if (!e.exact()) throw Undecided{};
    std::vector<Q> p = {e.lo};
    trim(p);
    return p;
  }
  switch (n.kind) {
    case K::name:
      if (n.ref == Ref::s) return {Q(0), Q(1)};
      if (n.ref == Ref::polynomial) return polynomial_of_slot(n.slot);
      if (n.ref == Ref::let) {
        TopLevel top(bound_);
        return polynomial(let_tree(scope_, n));
      }
      break;
    case K::neg: return add(std::vector<Q>{}, polynomial(n.args[0]), -1);
    case K::add: return add(polynomial(n.args[0]), polynomial(n.args[1]), 1);
    case K::sub: return add(polynomial(n.args[0]), polynomial(n.args[1]), -1);
    case K::mul: return multiply(polynomial(n.args[0]), polynomial(n.args[1]));
    case K::div: {
      const Enclosure d = scalar(n.args[1]);
      if (!d.exact()) throw Undecided{};
      if (d.lo == 0) fail("division-by-zero", "claim file", print(n.args[1]), "a denominator vanishes at this point", "");
      return multiply(polynomial(n.args[0]), std::vector<Q>{Q(1 / d.lo)});
    }
    case K::pow: {
      const long k = integer(n.args[1]);
      if (k < 0 || k > kMaxPower)
        fail("bad-claim-file", "claim file", print(n), "a polynomial power outside 0 ... 256", "0 <= k <= 256");
      return power(polynomial(n.args[0]), k);
    }
    case K::call:
      if (n.ref == Ref::polynomial) return compose(polynomial_of_slot(n.slot), polynomial(n.args[0]));
      if (n.builtin == B::diff) return derivative(polynomial(n.args[0]));
      if (n.builtin == B::sum || n.builtin == B::prod) {
        const bool sum = n.builtin == B::sum;
        const long lo = integer(n.args[2]), hi = integer(n.args[3]);
        if (hi - lo >= kMaxSumTerms) fail("number-too-large", "claim file", print(n), "a sum or product of more than 256 terms", "");
        std::vector<Q> total = sum ? std::vector<Q>{} : std::vector<Q>{Q(1)};
        bound_.push_back(0);
        for (long k = lo; k <= hi; ++k) {
          bound_.back() = k;
          total = sum ? add(total, polynomial(n.args[0]), 1) : multiply(total, polynomial(n.args[0]));
        }
        bound_.pop_back();
        return total;
      }
      break;
    default: break;
  }
  fail("bad-claim-file", "claim file", print(n), "not a polynomial", "");  // unreachable after resolve
}

Truth Exact::truth(const Node& n) {
  auto negate = [](Truth t) { return t == Truth::unknown ? t : t == Truth::yes ? Truth::no : Truth::yes; };
  switch (n.kind) {
    case K::boolean: return proofs::truth(n.truth);
    case K::name:
      if (n.ref == Ref::let) {
        TopLevel top(bound_);
        return truth(let_tree(scope_, n));
      }
      break;
    case K::logic_not: return negate(truth(n.args[0]));
    case K::logic_and:
    case K::logic_or: {
      // Kleene: a decided false (true) settles a conjunction (disjunction) whatever else.
      const Truth settle = n.kind == K::logic_and ? Truth::no : Truth::yes;
      Truth r = negate(settle);
      for (const Node& a : n.args) {
        const Truth t = truth(a);
        if (t == settle) return settle;
        if (t == Truth::unknown) r = Truth::unknown;
      }
      return r;
    }
    case K::implies: {
      const Truth a = truth(n.args[0]);
      if (a == Truth::no) return Truth::yes;
      const Truth b = truth(n.args[1]);
      if (b == Truth::yes) return Truth::yes;
      return a == Truth::yes && b == Truth::no ? Truth::no : Truth::unknown;
    }
    case K::iff: {
      const Truth a = truth(n.args[0]), b = truth(n.args[1]);
      if (a == Truth::unknown || b == Truth::unknown) return Truth::unknown;
      return proofs::truth(a == b);
    }
    case K::chain: return chain(n);
    case K::call: return call_truth(n);
    default: break;
  }
  fail("bad-claim-file", "claim file", print(n), "not a formula", "");  // unreachable after resolve
}

Truth Exact::chain(const Node& n) {
  Truth r = Truth::yes;
  for (std::size_t i = 0; i < n.rels.size(); ++i) {
    const Node &l = n.args[i], &x = n.args[i + 1];
    Truth t = Truth::unknown;
    try {
      if (l.type == Type::polynomial || x.type == Type::polynomial) {
        const bool equal = polynomial(l) == polynomial(x);
        t = proofs::truth(n.rels[i] == Rel::eq ? equal : !equal);
      } else {
        const Enclosure a = scalar(l), b = scalar(x);
        auto less = [](const Enclosure& p, const Enclosure& q) {  // p < q: yes, no, or unknown
          return p.hi < q.lo ? Truth::yes : p.lo >= q.hi ? Truth::no : Truth::unknown;
        };
        auto flip = [](Truth v) { return v == Truth::unknown ? v : v == Truth::yes ? Truth::no : Truth::yes; };
        const bool exact = a.exact() && b.exact();
        const Truth eq = exact ? proofs::truth(a.lo == b.lo) : (a.hi < b.lo || b.hi < a.lo) ? Truth::no : Truth::unknown;
        switch (n.rels[i]) {
          case Rel::lt: t = exact ? proofs::truth(a.lo < b.lo) : less(a, b); break;
          case Rel::le: t = exact ? proofs::truth(a.lo <= b.lo) : flip(less(b, a)); break;
          case Rel::gt: t = exact ? proofs::truth(a.lo > b.lo) : less(b, a); break;
          case Rel::ge: t = exact ? proofs::truth(a.lo >= b.lo) : flip(less(a, b)); break;
          case Rel::eq: t = eq; break;
          case Rel::ne: t = flip(eq); break;
        }
      }
    } catch (const Undecided&) {
      t = Truth::unknown;
    }
    if (t == Truth::no) return Truth::no;
    if (t == Truth::unknown) r = Truth::unknown;
  }
  return r;
}

Truth Exact::call_truth(const Node& n) {
  switch (n.builtin) {
    case B::all: case B::any: {
      // Kleene over the index range: a decided false (true) settles all (any).
      const Truth settle = n.builtin == B::all ? Truth::no : Truth::yes;
      Truth r = settle == Truth::no ? Truth::yes : Truth::no;
      const long lo = integer(n.args[2]), hi = integer(n.args[3]);
      if (hi - lo >= kMaxSumTerms) fail("number-too-large", "claim file", print(n), "a range of more than 256 indices", "");
      bound_.push_back(0);
      for (long k = lo; k <= hi; ++k) {
        bound_.back() = k;
        Truth t = Truth::unknown;
        try {
          t = truth(n.args[0]);
        } catch (const Undecided&) {
        }
        if (t == settle) {
          r = settle;
          break;
        }
        if (t == Truth::unknown) r = Truth::unknown;
      }
      bound_.pop_back();
      return r;
    }
    case B::stable: case B::schur_stable: case B::sector_stable: case B::shifted_stable: {
      std::vector<Q> p;
      try {
        p = polynomial(n.args[0]);
      } catch (const Undecided&) {
        return Truth::unknown;
      }
      const std::string name = print(n.args[0]);
      if (p.empty()) degenerate(name);
      if (n.builtin == B::stable) {
        witness(polynomial_witness(name + " at the point", p));
        return proofs::truth(geom::is_hurwitz(geom::Polynomial(p)));
      }
      const Enclosure x = n.builtin == B::schur_stable ? Enclosure{} : scalar(n.args[1]);
      if (!x.exact()) return Truth::unknown;
      if (n.builtin == B::shifted_stable) {
        // Re s < -sigma for every root of P  <=>  P(s - sigma) is Hurwitz.
        const std::vector<Q> h = compose(p, std::vector<Q>{-x.lo, Q(1)});
        witness(polynomial_witness(name + "(s - " + stabgeom::to_string(x.lo) + ") at the point (Hurwitz iff " + name +
                                       " is stable with margin " + stabgeom::to_string(x.lo) + ")",
                                   h));
        return proofs::truth(geom::is_hurwitz(geom::Polynomial(h)));
      }
      if (n.builtin == B::sector_stable) {
        if (x.lo <= 0)
          fail("bad-claim-file", "claim file", stabgeom::to_string(x.lo), "sector_stable needs mu > 0 (the sector's slope)", "mu > 0");
        const geom::Polynomial sp = geom::sector_polynomial(geom::Polynomial(p), x.lo);
        const std::vector<Q> c(sp.coefficients().begin(), sp.coefficients().end());
        witness(polynomial_witness("|" + name + "(w (" + stabgeom::to_string(x.lo) + " - j))|^2 at the point (Hurwitz iff " + name +
                                       " is in the sector)",
                                   c));
        return proofs::truth(geom::is_hurwitz(sp));
      }
      const std::vector<Q> m = moebius(p);
      witness(polynomial_witness("the Moebius image (w - 1)^n " + name + "((w + 1)/(w - 1)) at the point (Hurwitz of degree " +
                                     std::to_string(p.size() - 1) + " iff " + name + " is Schur stable)",
                                 m.empty() ? std::vector<Q>{Q(0)} : m));
      return proofs::truth(m.size() == p.size() && (m.size() == 1 || geom::is_hurwitz(geom::Polynomial(m))));
    }
    case B::real_simple_roots: case B::interlaced: {
      std::vector<geom::Polynomial> ps;
      try {
        for (const Node& a : n.args) ps.emplace_back(polynomial(a));
      } catch (const Undecided&) {
        return Truth::unknown;
      }
      for (std::size_t k = 0; k < ps.size(); ++k) {
        const std::string name = print(n.args[k]);
        if (ps[k].is_zero()) degenerate(name);
        const auto& c = ps[k].coefficients();
        witness(polynomial_witness(name + " at the point", std::vector<Q>(c.begin(), c.end())));
      }
      for (const auto& p : ps)
        if (!real_simple(p)) return Truth::no;
      if (n.builtin == B::real_simple_roots) return Truth::yes;
      // Strict alternation: no common root, and the other polynomial changes sign between
      // any two consecutive roots of either (an odd number of its roots in every gap, which
      // with both counts leaves exactly one).
      if (geom::gcd(ps[0], ps[1]).degree() > 0) return Truth::no;
      auto alternates = [](const geom::Polynomial& p, const geom::Polynomial& q) {
        const std::vector<int> s = signs_at_roots(p, q);
        for (std::size_t i = 0; i + 1 < s.size(); ++i)
          if (s[i] * s[i + 1] >= 0) return false;
        return true;
      };
      return proofs::truth(alternates(ps[0], ps[1]) && alternates(ps[1], ps[0]));
    }
    case B::region_empty: case B::region_convex: case B::region_bounded: {
      const PlaneRegion* found = nullptr;
      try {
        found = &region(n);
      } catch (const Undecided&) {
        return Truth::unknown;
      }
      const PlaneRegion& r = *found;
      if (n.builtin == B::region_empty) return proofs::truth(r.topology.empty);
      // The empty set is bounded and convex, as `stabgeom region --json` says (docs/claim-language.md).
      if (n.builtin == B::region_bounded) return proofs::truth(!r.topology.unbounded);
      return r.topology.empty ? Truth::yes : r.convexity.convex;  // region_convex
    }
    case B::none: case B::rhp_roots: case B::axis_roots: case B::lhp_roots: case B::degree: case B::diff: case B::coeff:
    case B::floor: case B::sum: case B::prod: case B::region_components: case B::curve_self_intersections:
    case B::curve_cusps: case B::sup_k1: case B::inf_k1: case B::sup_k2: case B::inf_k2: break;
  }
  fail("bad-claim-file", "claim file", print(n), "not a predicate", "");  // unreachable after resolve
}

geom::Gamma Exact::gamma_of(const Node& call) {
  const Node* g = gamma_argument(call);
  if (!g) return geom::Gamma::hurwitz();
  std::vector<Q> v;
  for (const Node& a : g->args) {
    const Enclosure e = scalar(a);
    if (!e.exact()) throw Undecided{};
    v.push_back(e.lo);
  }
  // The region's own check: bad-gamma with the values it read (sector(c - 1) at c = 1/2).
  const geom::RootRegion& region = *geom::root_region_named(g->name);
  std::string values;
  for (const Q& q : v) values += (values.empty() ? "" : ", ") + stabgeom::to_string(q);
  return geom::Gamma(region, std::move(v), "claim file: " + print(*g), g->name + "(" + values + ")");
}

std::string Exact::region_key(const Node& call) {
  const long slot = polynomial_arguments(call) == 0 ? -1 : static_cast<long>(call.args[0].slot);
  return std::to_string(slot) + " " + gamma_of(call).spec();
}

geom::Section Exact::section_of(const Node& call) {
  if (polynomial_arguments(call) == 0) {
    std::array<geom::Polynomial, 3> p;
    for (std::size_t k = 0; k < 3; ++k) p[k] = geom::Polynomial(polynomial((*plane_.section)[k]));
    geom::Section s;
    s.p0 = p[0], s.p1 = p[1], s.p2 = p[2];
    s.gamma = gamma_of(call);
    return s;
  }
  const std::vector<Q> a = polynomial(call.args[0]);
  const auto [i, j] = *plane_.axes;
  if (static_cast<long>(a.size()) - 1 < j)
    fail("degenerate-polynomial", "claim file", print(call.args[0]),
         "the plane's axis a" + std::to_string(j) + " is above the polynomial's degree at this point", "");
  geom::Section s = geom::Section::coefficient_plane(a, i, j);
  s.gamma = gamma_of(call);
  return s;
}

PlaneRegion& Exact::region(const Node& call) {
  const std::string key = region_key(call);
  if (const auto it = regions_.find(key); it != regions_.end()) return it->second;
  const geom::Section s = section_of(call);
  if (!plotted_) plotted_ = s;
  if (polynomial_arguments(call) > 0) {
    const std::vector<Q> a = polynomial(call.args[0]);
    const std::string gamma = s.gamma.is_hurwitz() ? "" : " --gamma " + s.gamma.spec();
    witness({"the plane of " + print(call.args[0]) + (gamma.empty() ? "" : " along " + s.gamma.spec()), "",
             plane_command("region", a, plane_.axes->first, plane_.axes->second) + gamma});
  }
  return regions_.emplace(key, section_region(s, true)).first->second;
}

std::optional<Exact::Enclosure> Exact::region_number(const Node& n) {
  std::string key;
  PlaneRegion* found = nullptr;
  try {
    key = region_key(n);
    found = &region(n);
  } catch (const Undecided&) {
    return std::nullopt;
  }
  PlaneRegion& r = *found;
  auto exact = [](long v) { return Enclosure{Q(v), Q(v)}; };
  // The exact extremes of a bounded, non-empty region; otherwise undecided.
  auto extreme = [&](geom::ExtremeValue geom::ExactBox::*which) -> std::optional<Enclosure> {
    if (!boxes_.count(key)) boxes_[key] = geom::ExactRegion(r.section).exact_box();
    const auto& box = boxes_[key];
    if (!box) return std::nullopt;
    const geom::ExtremeValue& e = (*box).*which;
    return Enclosure{e.lo, e.hi};
  };
  switch (n.builtin) {
    case B::region_components: return exact(r.topology.components);
    case B::sup_k1: return extreme(&geom::ExactBox::k1_sup);
    case B::inf_k1: return extreme(&geom::ExactBox::k1_inf);
    case B::sup_k2: return extreme(&geom::ExactBox::k2_sup);
    case B::inf_k2: return extreme(&geom::ExactBox::k2_inf);
    case B::curve_cusps: case B::curve_self_intersections: break;
    case B::none: case B::stable: case B::schur_stable: case B::sector_stable: case B::shifted_stable:
    case B::real_simple_roots: case B::interlaced: case B::rhp_roots: case B::axis_roots: case B::lhp_roots:
    case B::degree: case B::diff: case B::coeff: case B::floor: case B::sum: case B::prod: case B::all: case B::any:
    case B::region_empty: case B::region_convex: case B::region_bounded:
      throw InternalError("region_number of " + print(n));
  }
  // A plane whose two coordinates meet P(jw) in a singular system (both of even powers, say)
  // has no D-curve at this point, only lines or nothing: its cusps and crossings are undefined.
  if (!r.dd.has_curve()) throw Undecided{};
  const geom::ParametricCurve curve = geom::as_parametric(r.dd);
  if (n.builtin == B::curve_cusps) {
    if (!cusps_.count(key)) cusps_[key] = static_cast<int>(geom::analyse_curve(curve).singular.size());
    return exact(cusps_[key]);
  }
  if (!crossings_.count(key)) {
    const auto si = geom::find_self_intersections(curve);
    if (si.overlap) return std::nullopt;  // infinitely many
    crossings_[key] = static_cast<int>(si.points.size());
  }
  return exact(crossings_[key]);
}

// ---- Floating ----

namespace {

struct Floating {
  const Scope& scope;
  const Instance& instance;
  const std::vector<double>& point;
  std::vector<long> bound;

  long integer(const Node& n) { return std::lround(scalar(n)); }

  std::vector<double> definition(std::size_t slot) {
    TopLevel top(bound);
    return poly(scope.polynomials[slot].tree);
  }

  double scalar(const Node& n) {
    switch (n.kind) {
      case K::number: return to_double(n.value);
      case K::name:
        switch (n.ref) {
          case Ref::parameter: return point[instance.scalars[n.slot]];
          case Ref::family: return static_cast<double>(instance.families[n.slot]);
          case Ref::bound: return static_cast<double>(bound[n.slot]);
          case Ref::let: {
            TopLevel top(bound);
            return scalar(let_tree(scope, n));
          }
          default: break;
        }
        break;
      case K::index: {
        const long k = integer(n.args[0]);
        const std::optional<std::size_t> at = instance.indexed[n.slot].at(k);
        return at ? point[*at] : std::numeric_limits<double>::quiet_NaN();
      }
      case K::neg: return -scalar(n.args[0]);
      case K::add: return scalar(n.args[0]) + scalar(n.args[1]);
      case K::sub: return scalar(n.args[0]) - scalar(n.args[1]);
      case K::mul: return scalar(n.args[0]) * scalar(n.args[1]);
      case K::div: return scalar(n.args[0]) / scalar(n.args[1]);
      case K::pow: return std::pow(scalar(n.args[0]), static_cast<double>(integer(n.args[1])));
      case K::call: {
        if (n.ref == Ref::polynomial) return value_at(definition(n.slot), scalar(n.args[0]));
        if (n.builtin == B::sum || n.builtin == B::prod) {
          const bool sum = n.builtin == B::sum;
          double total = sum ? 0 : 1;
          const long lo = integer(n.args[2]), hi = std::min(integer(n.args[3]), lo + kMaxSumTerms);
          bound.push_back(0);
          for (long k = lo; k <= hi; ++k) bound.back() = k, total = sum ? total + scalar(n.args[0]) : total * scalar(n.args[0]);
          bound.pop_back();
          return total;
        }
        if (n.builtin == B::floor) return std::floor(scalar(n.args[0]));
        const std::vector<double> p = poly(n.args[0]);
        if (n.builtin == B::coeff) {
          const long k = integer(n.args[1]);
          return k >= 0 && k < static_cast<long>(p.size()) ? p[static_cast<std::size_t>(k)] : 0.0;
        }
        if (n.builtin == B::degree) return static_cast<double>(p.size()) - 1;
        if (p.empty()) return std::numeric_limits<double>::quiet_NaN();
        const geom::RootCounts c = geom::count_roots_eigen(p);
        switch (n.builtin) {
          case B::rhp_roots: return c.rhp;
          case B::axis_roots: return c.axis;
          case B::lhp_roots: return c.lhp;
          // Region numbers have no floating view (Builtin::region): such claims are sampled.
          case B::region_components: case B::curve_self_intersections: case B::curve_cusps: case B::sup_k1:
          case B::inf_k1: case B::sup_k2: case B::inf_k2:
          case B::none: case B::stable: case B::schur_stable: case B::sector_stable: case B::shifted_stable:
          case B::real_simple_roots: case B::interlaced: case B::degree: case B::diff: case B::coeff: case B::floor:
          case B::sum: case B::prod: case B::all: case B::any: case B::region_empty: case B::region_convex:
          case B::region_bounded: break;
        }
        return std::numeric_limits<double>::quiet_NaN();
      }
      default: break;
    }
    return std::numeric_limits<double>::quiet_NaN();
  }

  std::vector<double> poly(const Node& n) {
    if (n.type != Type::polynomial) {
      std::vector<double> p = {scalar(n)};
      trim(p);
      return p;
    }
    switch (n.kind) {
      case K::name:
        if (n.ref == Ref::s) return {0.0, 1.0};
        if (n.ref == Ref::polynomial) return definition(n.slot);
        if (n.ref == Ref::let) {
          TopLevel top(bound);
          return poly(let_tree(scope, n));
        }
        break;
      case K::neg: return add(std::vector<double>{}, poly(n.args[0]), -1);
      case K::add: return add(poly(n.args[0]), poly(n.args[1]), 1);
      case K::sub: return add(poly(n.args[0]), poly(n.args[1]), -1);
      case K::mul: return multiply(poly(n.args[0]), poly(n.args[1]));
      case K::div: return multiply(poly(n.args[0]), std::vector<double>{1 / scalar(n.args[1])});
      case K::pow: return power(poly(n.args[0]), std::clamp(integer(n.args[1]), 0L, kMaxPower));
      case K::call:
        if (n.ref == Ref::polynomial) return compose(definition(n.slot), poly(n.args[0]));
        if (n.builtin == B::diff) return derivative(poly(n.args[0]));
        if (n.builtin == B::sum || n.builtin == B::prod) {
          const bool sum = n.builtin == B::sum;
          std::vector<double> total = sum ? std::vector<double>{} : std::vector<double>{1.0};
          const long lo = integer(n.args[2]), hi = std::min(integer(n.args[3]), lo + kMaxSumTerms);
          bound.push_back(0);
          for (long k = lo; k <= hi; ++k)
            bound.back() = k, total = sum ? add(total, poly(n.args[0]), 1) : multiply(total, poly(n.args[0]));
          bound.pop_back();
          return total;
        }
        break;
      default: break;
    }
    return {};
  }

  // The largest value of g over the roots of p; -inf without roots, NaN for the zero
  // polynomial.
  template <class G>
  double worst_root(const std::vector<double>& p, G g) {
    if (p.empty()) return std::numeric_limits<double>::quiet_NaN();
    double m = -HUGE_VAL;
    for (const auto& z : float_roots(p)) m = std::max(m, g(z));
    return m;
  }

  // real_simple_roots: the smallest gap between the real roots, relative to their size,
  // where every root is real to rounding (a double root has gap 0); minus the largest
  // relative imaginary part where some root is not.
  double simple_real_margin(const std::vector<double>& p) {
    if (p.empty()) return std::numeric_limits<double>::quiet_NaN();
    const std::vector<std::complex<double>> z = float_roots(p);
    if (z.size() <= 1) return HUGE_VAL;
    double imaginary = 0, size = 1;
    std::vector<double> re;
    for (const auto& r : z) {
      imaginary = std::max(imaginary, std::fabs(r.imag()) / (1 + std::abs(r)));
      size = std::max(size, 1 + std::abs(r));
      re.push_back(r.real());
    }
    if (imaginary > 1e-7) return -imaginary;
    std::sort(re.begin(), re.end());
    double gap = HUGE_VAL;
    for (std::size_t i = 0; i + 1 < re.size(); ++i) gap = std::min(gap, (re[i + 1] - re[i]) / size);
    return gap;
  }

  // interlaced: both real_simple_roots margins and the smallest gap of the merged roots,
  // relative to their size; -1 where the merged list does not alternate.
  double interlaced_margin(const std::vector<double>& p, const std::vector<double>& q) {
    const double m = std::min(simple_real_margin(p), simple_real_margin(q));
    if (!(m > 0)) return m;
    std::vector<std::pair<double, int>> merged;
    double size = 1;
    for (int k = 0; k < 2; ++k)
      for (const auto& z : float_roots(k == 0 ? p : q)) merged.push_back({z.real(), k}), size = std::max(size, 1 + std::abs(z));
    std::sort(merged.begin(), merged.end());
    double gap = HUGE_VAL;
    for (std::size_t i = 0; i + 1 < merged.size(); ++i) {
      if (merged[i].second == merged[i + 1].second) return -1;
      gap = std::min(gap, (merged[i + 1].first - merged[i].first) / size);
    }
    return std::min(m, gap);
  }

  double truth(const Node& n) {
    switch (n.kind) {
      case K::boolean: return n.truth ? 1 : -1;
      case K::name:
        if (n.ref == Ref::let) {
          TopLevel top(bound);
          return truth(let_tree(scope, n));
        }
        break;
      case K::logic_not: return -truth(n.args[0]);
      case K::logic_and: case K::logic_or: {
        double m = n.kind == K::logic_and ? HUGE_VAL : -HUGE_VAL;
        for (const Node& a : n.args) m = n.kind == K::logic_and ? std::min(m, truth(a)) : std::max(m, truth(a));
        return m;
      }
      case K::implies: return std::max(-truth(n.args[0]), truth(n.args[1]));
      case K::iff: {
        const double a = truth(n.args[0]), b = truth(n.args[1]);
        return std::min(std::max(-a, b), std::max(-b, a));
      }
      case K::chain: {
        double m = HUGE_VAL;
        for (std::size_t i = 0; i < n.rels.size(); ++i) {
          const Node &l = n.args[i], &x = n.args[i + 1];
          double link;
          if (l.type == Type::polynomial || x.type == Type::polynomial) {
            const std::vector<double> d = add(poly(l), poly(x), -1);
            double size = 0;
            for (double c : d) size = std::max(size, std::fabs(c));
            link = n.rels[i] == Rel::eq ? -size : size;
          } else {
            const double a = scalar(l), b = scalar(x), scale = 1 + std::fabs(a) + std::fabs(b);
            switch (n.rels[i]) {
              case Rel::lt: case Rel::le: link = (b - a) / scale; break;
              case Rel::gt: case Rel::ge: link = (a - b) / scale; break;
              case Rel::eq: link = -std::fabs(a - b) / scale; break;
              default: link = std::fabs(a - b) / scale; break;
            }
          }
          m = std::min(m, link);
        }
        return m;
      }
      case K::call: {
        if (n.builtin == B::all || n.builtin == B::any) {
          const bool all = n.builtin == B::all;
          double m = all ? HUGE_VAL : -HUGE_VAL;
          const long lo = integer(n.args[2]), hi = std::min(integer(n.args[3]), lo + kMaxSumTerms);
          bound.push_back(0);
          for (long k = lo; k <= hi; ++k) bound.back() = k, m = all ? std::min(m, truth(n.args[0])) : std::max(m, truth(n.args[0]));
          bound.pop_back();
          return m;
        }
        const std::vector<double> p = poly(n.args[0]);
        // The rightmost root in the predicate's region gives the margin, as for stable.
        switch (n.builtin) {
          case B::stable: return -worst_root(p, [](std::complex<double> z) { return z.real(); });
          case B::shifted_stable: {
            const double sigma = scalar(n.args[1]);
            return -worst_root(p, [&](std::complex<double> z) { return z.real() + sigma; });
          }
          case B::sector_stable: {
            const double mu = scalar(n.args[1]), norm = std::sqrt(1 + mu * mu);
            return -worst_root(p, [&](std::complex<double> z) { return (std::fabs(z.imag()) + mu * z.real()) / norm; });
          }
          case B::schur_stable: return -worst_root(p, [](std::complex<double> z) { return std::abs(z) - 1; });
          case B::real_simple_roots: return simple_real_margin(p);
          case B::interlaced: return interlaced_margin(p, poly(n.args[1]));
          // Region predicates have no floating view (Builtin::region): such claims are sampled.
          case B::region_empty: case B::region_convex: case B::region_bounded:
          case B::none: case B::rhp_roots: case B::axis_roots: case B::lhp_roots: case B::degree: case B::diff:
          case B::coeff: case B::floor: case B::sum: case B::prod: case B::all: case B::any: case B::region_components:
          case B::curve_self_intersections: case B::curve_cusps: case B::sup_k1: case B::inf_k1: case B::sup_k2:
          case B::inf_k2: break;
        }
        break;
      }
      default: break;
    }
    return std::numeric_limits<double>::quiet_NaN();
  }
};

}  // namespace

double floating_truth(const Node& n, const Scope& scope, const Instance& instance, const std::vector<double>& point) {
  Floating f{scope, instance, point, {}};
  const double m = f.truth(n);
  // A constant has no roots: "stable" holds with every margin; keep the margin finite.
  if (std::isinf(m)) return m > 0 ? 1e300 : -1e300;
  return m;
}

}  // namespace stabgeom::proofs::formula
