#include "proofs/scaling.hpp"

#include <map>
#include <optional>

namespace stabgeom::proofs {
namespace {

using formula::Node;
using K = Node::Kind;
using B = formula::BuiltinId;
using formula::Ref;
using formula::Type;
using TopLevel = formula::OutsideSums;

// A scalar term's degree d (its value at lambda.p is lambda^d times its value at p), or
// nullopt for a term that is identically zero, which has every degree.
using Deg = std::optional<Q>;
// A polynomial in s: the degree of each coefficient, by power of s.
using PolyDeg = std::vector<Deg>;

std::string shown(const Deg& d) { return d ? stabgeom::to_string(*d) : "any (it is 0)"; }

[[noreturn]] void not_invariant(const Node& where, const std::string& reason) { throw NotInvariant{formula::print(where), reason}; }

class Checker {
 public:
  Checker(const formula::Scope& scope, const formula::Instance& instance, const std::vector<Q>& weights,
          std::vector<long> bound = {})
      : scope_(scope), instance_(instance), weights_(weights), bound_(std::move(bound)) {}

  void truth(const Node& n) {
    switch (n.kind) {
      case K::boolean: return;
      case K::name:
        if (n.ref == Ref::let) {
          TopLevel top(bound_);
          return truth(scope_.lets[n.slot].tree);
        }
        break;
      case K::logic_not: case K::logic_and: case K::logic_or: case K::implies: case K::iff:
        for (const Node& a : n.args) truth(a);
        return;
      case K::chain:
        for (std::size_t i = 0; i + 1 < n.args.size(); ++i) {
          const Node &l = n.args[i], &r = n.args[i + 1];
          if (l.type == Type::polynomial || r.type == Type::polynomial)
            (void)add(polynomial(l), polynomial(r), l, r);
          else
            (void)join(scalar(l), scalar(r), l, r);
        }
        return;
      case K::call: return call_truth(n);
      default: break;
    }
    not_invariant(n, "not a formula the scaling check knows");
  }

 private:
  const formula::Scope& scope_;
  const formula::Instance& instance_;
  const std::vector<Q>& weights_;
  std::vector<long> bound_;
  std::map<std::size_t, PolyDeg> polynomials_;

 public:
  // ---- Integers: fixed per instance ----
  Q integer(const Node& n) {
    switch (n.kind) {
      case K::number: return n.value;
      case K::name:
        if (n.ref == Ref::family) return Q(instance_.families[n.slot]);
        if (n.ref == Ref::bound) return Q(bound_[n.slot]);
        if (n.ref == Ref::let) {
          TopLevel top(bound_);
          return integer(scope_.lets[n.slot].tree);
        }
        break;
      case K::neg: return -integer(n.args[0]);
      case K::add: return integer(n.args[0]) + integer(n.args[1]);
      case K::sub: return integer(n.args[0]) - integer(n.args[1]);
      case K::mul: return integer(n.args[0]) * integer(n.args[1]);
      case K::div: {
        const Q d = integer(n.args[1]);
        if (d == 0) not_invariant(n, "a division by zero");
        return integer(n.args[0]) / d;
      }
      case K::call:
        if (n.builtin == B::floor) {
          const Q x = integer(n.args[0]);
          mpz_class f;
          mpz_fdiv_q(f.get_mpz_t(), x.get_num_mpz_t(), x.get_den_mpz_t());
          return Q(f);
        }
        break;
      default: break;
    }
    not_invariant(n, "an integer that is not fixed per instance");
  }

 private:
  long whole(const Node& n) {
    const Q q = integer(n);
    if (q.get_den() != 1 || !q.get_num().fits_slong_p() || abs(q) > 256) not_invariant(n, "an index or exponent that is no integer of at most 256");
    return q.get_num().get_si();
  }

  // ---- Scalars ----
  static Deg sum_of(const Deg& a, const Deg& b) { return a && b ? Deg(*a + *b) : std::nullopt; }
  // Two terms added or compared: of one degree, or one of them zero.
  static Deg join(const Deg& a, const Deg& b, const Node& l, const Node& r) {
    if (!a) return b;
    if (!b || *a == *b) return a;
    throw NotInvariant{formula::print(l) + " and " + formula::print(r),
                       formula::print(l) + " has degree " + shown(a) + " and " + formula::print(r) + " degree " + shown(b) +
                           " under the declared weights: their sum or comparison changes with the scale"};
  }
  PolyDeg add(const PolyDeg& a, const PolyDeg& b, const Node& l, const Node& r) {
    PolyDeg c(std::max(a.size(), b.size()));
    for (std::size_t k = 0; k < c.size(); ++k) {
      const Deg x = k < a.size() ? a[k] : std::nullopt, y = k < b.size() ? b[k] : std::nullopt;
      if (x && y && *x != *y) {
        const bool one = &l == &r;  // the terms of one sum (a composition, a sum over k)
        throw NotInvariant{one ? formula::print(l) : formula::print(l) + " and " + formula::print(r),
                           (one ? "the coefficients of s^" + std::to_string(k) + " it adds"
                                : "their coefficients of s^" + std::to_string(k)) +
                               " have degrees " + shown(x) + " and " + shown(y) +
                               " under the declared weights: the sum or comparison changes with the scale"};
      }
      c[k] = x ? x : y;
    }
    return c;
  }
  // `where`: the product (or power, composition) that the error names.
  PolyDeg multiply(const PolyDeg& a, const PolyDeg& b, const Node& where) {
    if (a.empty() || b.empty()) return {};
    PolyDeg c(a.size() + b.size() - 1);
    for (std::size_t i = 0; i < a.size(); ++i)
      for (std::size_t j = 0; j < b.size(); ++j) {
        const Deg t = sum_of(a[i], b[j]);
        if (c[i + j] && t && *c[i + j] != *t)
          not_invariant(where, "its coefficient of s^" + std::to_string(i + j) + " adds terms of degrees " + shown(c[i + j]) +
                                   " and " + shown(t) + " under the declared weights");
        if (t) c[i + j] = t;
      }
    return c;
  }

  Deg parameter(std::size_t index, const Node& n) {
    if (index >= weights_.size()) not_invariant(n, "a parameter outside the instance");
    return weights_[index];
  }

  Deg scalar(const Node& n) {
    if (n.type == Type::integer) {
      const Q v = integer(n);
      return v == 0 ? Deg() : Deg(Q(0));
    }
    switch (n.kind) {
      case K::number: return n.value == 0 ? Deg() : Deg(Q(0));
      case K::name:
        if (n.ref == Ref::parameter) return parameter(instance_.scalars[n.slot], n);
        if (n.ref == Ref::let) {
          TopLevel top(bound_);
          return scalar(scope_.lets[n.slot].tree);
        }
        break;
      case K::index: {
        const long k = whole(n.args[0]);
        const std::optional<std::size_t> at = instance_.indexed[n.slot].at(k);
        if (!at) not_invariant(n, "an index outside the parameter's indices");
        return parameter(*at, n);
      }
      case K::neg: return scalar(n.args[0]);
      case K::add: case K::sub: return join(scalar(n.args[0]), scalar(n.args[1]), n.args[0], n.args[1]);
      case K::mul: return sum_of(scalar(n.args[0]), scalar(n.args[1]));
      case K::div: {
        const Deg a = scalar(n.args[0]), b = scalar(n.args[1]);
        if (!b) not_invariant(n, "a division by zero");
        return a ? Deg(*a - *b) : a;
      }
      case K::pow: {
        const Deg a = scalar(n.args[0]);
        const long k = whole(n.args[1]);
        if (!a) return k > 0 ? a : Deg(Q(0));
        return Q(*a * k);
      }
      case K::call: return call_scalar(n);
      default: break;
    }
    not_invariant(n, "not a scalar the scaling check knows");
  }

  Deg call_scalar(const Node& n) {
    if (n.ref == Ref::polynomial) return value_at(polynomial_of_slot(n.slot), scalar(n.args[0]), n);
    switch (n.builtin) {
      case B::coeff: {
        const PolyDeg p = polynomial(n.args[0]);
        const long k = whole(n.args[1]);
        return k >= 0 && k < static_cast<long>(p.size()) ? p[static_cast<std::size_t>(k)] : Deg();
      }
      case B::floor: {
        const Deg x = scalar(n.args[0]);
        if (x && *x != 0) not_invariant(n, "floor of a term of degree " + shown(x) + ", which does not scale");
        return x;
      }
      case B::degree: (void)polynomial(n.args[0]); return Q(0);
      case B::rhp_roots: case B::axis_roots: case B::lhp_roots:
        (void)root_scale(polynomial(n.args[0]), n.args[0]);
        return Q(0);  // counts of roots in half-planes through 0 do not change when the roots scale
      case B::sum: case B::prod: {
        const bool sum = n.builtin == B::sum;
        const long lo = whole(n.args[2]), hi = whole(n.args[3]);
        Deg total = sum ? Deg() : Deg(Q(0));
        bound_.push_back(0);
        for (long k = lo; k <= hi; ++k) {
          bound_.back() = k;
          const Deg t = scalar(n.args[0]);
          total = sum ? join(total, t, n, n.args[0]) : sum_of(total, t);
        }
        bound_.pop_back();
        return total;
      }
      case B::region_components: case B::curve_self_intersections: case B::curve_cusps:
      case B::sup_k1: case B::inf_k1: case B::sup_k2: case B::inf_k2:
        not_invariant(n, "region and curve predicates are not checked for invariance: a claim that uses them declares no scaling");
      case B::none: case B::stable: case B::schur_stable: case B::sector_stable: case B::shifted_stable:
      case B::real_simple_roots: case B::interlaced: case B::diff: case B::all: case B::any:
      case B::region_empty: case B::region_convex: case B::region_bounded: break;
    }
    not_invariant(n, "not a scalar the scaling check knows");
  }

  // P(x): the sum of c_k x^k, each of one degree.
  Deg value_at(const PolyDeg& p, const Deg& x, const Node& n) {
    Deg total;
    for (std::size_t k = 0; k < p.size(); ++k) {
      Deg t = p[k];
      for (std::size_t i = 0; i < k && t; ++i) t = sum_of(t, x);
      if (total && t && *total != *t)
        not_invariant(n, "its terms of s^" + std::to_string(k) + " and below have degrees " + shown(t) + " and " + shown(total) +
                             ": the argument does not scale as the polynomial's roots do");
      if (t) total = t;
    }
    return total;
  }

  // ---- Polynomials in s ----
  PolyDeg polynomial_of_slot(std::size_t slot) {
    if (const auto it = polynomials_.find(slot); it != polynomials_.end()) return it->second;
    TopLevel top(bound_);
    PolyDeg p = polynomial(scope_.polynomials[slot].tree);
    polynomials_[slot] = p;
    return p;
  }

  PolyDeg compose(const PolyDeg& p, const PolyDeg& q, const Node& n) {
    PolyDeg total, power = {Deg(Q(0))};
    for (std::size_t k = 0; k < p.size(); ++k) {
      if (k > 0) power = multiply(power, q, n);
      if (p[k]) total = add(total, multiply(PolyDeg{p[k]}, power, n), n, n);
    }
    return total;
  }

  PolyDeg polynomial(const Node& n) {
    if (n.type != Type::polynomial) {
      const Deg d = scalar(n);
      return d ? PolyDeg{d} : PolyDeg{};
    }
    switch (n.kind) {
      case K::name:
        if (n.ref == Ref::s) return {Deg(), Deg(Q(0))};
        if (n.ref == Ref::polynomial) return polynomial_of_slot(n.slot);
        if (n.ref == Ref::let) {
          TopLevel top(bound_);
          return polynomial(scope_.lets[n.slot].tree);
        }
        break;
      case K::neg: return polynomial(n.args[0]);
      case K::add: case K::sub: return add(polynomial(n.args[0]), polynomial(n.args[1]), n.args[0], n.args[1]);
      case K::mul: return multiply(polynomial(n.args[0]), polynomial(n.args[1]), n);
      case K::div: {
        PolyDeg p = polynomial(n.args[0]);
        const Deg d = scalar(n.args[1]);
        if (!d) not_invariant(n, "a division by zero");
        for (Deg& c : p)
          if (c) c = *c - *d;
        return p;
      }
      case K::pow: {
        const long k = whole(n.args[1]);
        if (k < 0) not_invariant(n, "a negative power of a polynomial");
        const PolyDeg base = polynomial(n.args[0]);
        PolyDeg r = {Deg(Q(0))};
        for (long i = 0; i < k; ++i) r = multiply(r, base, n);
        return r;
      }
      case K::call:
        if (n.ref == Ref::polynomial) return compose(polynomial_of_slot(n.slot), polynomial(n.args[0]), n);
        if (n.builtin == B::diff) {
          const PolyDeg p = polynomial(n.args[0]);
          return p.size() <= 1 ? PolyDeg{} : PolyDeg(p.begin() + 1, p.end());
        }
        if (n.builtin == B::sum || n.builtin == B::prod) {
          const bool sum = n.builtin == B::sum;
          const long lo = whole(n.args[2]), hi = whole(n.args[3]);
          PolyDeg total = sum ? PolyDeg{} : PolyDeg{Deg(Q(0))};
          bound_.push_back(0);
          for (long k = lo; k <= hi; ++k) {
            bound_.back() = k;
            total = sum ? add(total, polynomial(n.args[0]), n, n.args[0]) : multiply(total, polynomial(n.args[0]), n);
          }
          bound_.pop_back();
          return total;
        }
        break;
      default: break;
    }
    not_invariant(n, "not a polynomial the scaling check knows");
  }

  // The u with coefficient degrees D - k u for every nonzero coefficient: the roots then scale
  // by lambda^u. nullopt where fewer than two coefficients are nonzero (any u fits).
  std::optional<Q> root_scale(const PolyDeg& p, const Node& n) {
    std::optional<std::pair<long, Q>> first;
    std::optional<Q> u;
    for (std::size_t k = 0; k < p.size(); ++k) {
      if (!p[k]) continue;
      if (!first) {
        first = {static_cast<long>(k), *p[k]};
        continue;
      }
      const Q slope = (first->second - *p[k]) / Q(static_cast<long>(k) - first->first);
      if (u && *u != slope)
        not_invariant(n, "its coefficients' degrees are not D - k u for one u (that of s^" + std::to_string(k) + " is " +
                             shown(p[k]) + "): its roots do not all scale alike");
      u = slope;
    }
    return u;
  }

  void call_truth(const Node& n) {
    switch (n.builtin) {
      case B::all: case B::any: {
        const long lo = whole(n.args[2]), hi = whole(n.args[3]);
        bound_.push_back(0);
        for (long k = lo; k <= hi; ++k) {
          bound_.back() = k;
          truth(n.args[0]);
        }
        bound_.pop_back();
        return;
      }
      case B::stable: case B::real_simple_roots: (void)root_scale(polynomial(n.args[0]), n.args[0]); return;
      case B::schur_stable: {
        const std::optional<Q> u = root_scale(polynomial(n.args[0]), n.args[0]);
        if (u && *u != 0) not_invariant(n, "the roots scale by lambda^" + stabgeom::to_string(*u) + ", and the unit disc does not");
        return;
      }
      case B::sector_stable: {
        (void)root_scale(polynomial(n.args[0]), n.args[0]);
        const Deg mu = scalar(n.args[1]);
        if (mu && *mu != 0) not_invariant(n, "the sector's slope has degree " + shown(mu) + ": a sector through 0 does not scale");
        return;
      }
      case B::shifted_stable: {
        const std::optional<Q> u = root_scale(polynomial(n.args[0]), n.args[0]);
        const Deg sigma = scalar(n.args[1]);
        if (sigma && u && *sigma != *u)
          not_invariant(n, "the roots scale by lambda^" + stabgeom::to_string(*u) + " and the margin by lambda^" + shown(sigma));
        if (sigma && !u && *sigma != 0)
          not_invariant(n, "the margin has degree " + shown(sigma) + " and the polynomial's roots no determined scale");
        return;
      }
      case B::interlaced: {
        const std::optional<Q> u = root_scale(polynomial(n.args[0]), n.args[0]);
        const std::optional<Q> v = root_scale(polynomial(n.args[1]), n.args[1]);
        if (u && v && *u != *v)
          not_invariant(n, "the two polynomials' roots scale by lambda^" + stabgeom::to_string(*u) + " and lambda^" +
                               stabgeom::to_string(*v));
        return;
      }
      case B::region_empty: case B::region_convex: case B::region_bounded:
        not_invariant(n, "region and curve predicates are not checked for invariance: a claim that uses them declares no scaling");
      case B::none: case B::rhp_roots: case B::axis_roots: case B::lhp_roots: case B::degree: case B::diff: case B::coeff:
      case B::floor: case B::sum: case B::prod: case B::region_components: case B::curve_self_intersections:
      case B::curve_cusps: case B::sup_k1: case B::inf_k1: case B::sup_k2: case B::inf_k2: break;
    }
    not_invariant(n, "not a predicate the scaling check knows");
  }
};

}  // namespace

void check_invariance(const formula::Scope& scope, const formula::Instance& instance,
                      const std::vector<const formula::Node*>& hypotheses, const formula::Node& conclusion,
                      const std::vector<Q>& weights) {
  Checker c(scope, instance, weights);
  for (const formula::Node* h : hypotheses) c.truth(*h);
  c.truth(conclusion);
}

OrbitRange orbit_of(const Q& lo, const Q& hi) {
  OrbitRange r;
  if (lo >= 0) r.has_lo = true, r.lo_open = lo > 0;
  if (hi <= 0) r.has_hi = true, r.hi_open = hi < 0;
  return r;
}

std::optional<Q> fixed_value(const formula::Scope& scope, const formula::Instance& instance, const formula::Node& n,
                             std::vector<long> bound) {
  const std::vector<Q> none;
  try {
    return Checker(scope, instance, none, std::move(bound)).integer(n);
  } catch (const NotInvariant&) {
    return std::nullopt;
  }
}

std::string normalised_domain(const Scaling& s, const std::vector<Parameter>& parameters) {
  std::string out;
  for (std::size_t i = 0; i < parameters.size(); ++i) {
    if (i == s.fixed || i >= s.weights.size() || s.weights[i] == 0) continue;
    const OrbitRange r = orbit_of(parameters[i].lo, parameters[i].hi);
    std::string range = r.has_lo && r.has_hi ? " = 0" : r.has_lo ? (r.lo_open ? " > 0" : " >= 0") : r.has_hi ? (r.hi_open ? " < 0" : " <= 0") : " real";
    out += (out.empty() ? "" : ", ") + parameters[i].name + range;
  }
  return "every " + (out.empty() ? std::string("point") : out) + " with " + parameters[s.fixed].name + " = 1";
}

}  // namespace stabgeom::proofs
