#include "proofs/expansion.hpp"

#include <algorithm>

namespace stabgeom::proofs::expansion {
namespace {

using formula::Node;
using K = Node::Kind;
using B = formula::BuiltinId;
using formula::Ref;
using formula::Type;
using TopLevel = formula::OutsideSums;
using multivariate::constant;
using multivariate::is_constant;
using Mono = multivariate::Monomial;

constexpr std::size_t kMaxTerms = 5000;
// Term products one expander may compute: a bound on its time (about half a second here) that
// does not depend on the machine. Kuznetsov-Nikolaev's factored conclusion at n = 10 takes 13 843.
constexpr std::size_t kMaxWork = 1000000;

Q constant_of(const Poly& p) { return p.empty() ? Q(0) : p.begin()->second; }

}  // namespace

Quot number(const Q& v, std::size_t vars) { return {constant(vars, v), constant(vars, Q(1))}; }

Quot variable(std::size_t i, std::size_t vars) {
  Mono m(vars, 0);
  m[i] = 1;
  return {{{m, Q(1)}}, constant(vars, Q(1))};
}

Poly times(const Poly& a, const Poly& b, const Node& where) {
  Poly r = multivariate::times(a, b);
  if (r.size() > kMaxTerms) throw Unexpandable{formula::print(where), "its expansion has more than 5000 terms"};
  return r;
}

Quot tidy(Quot q) {
  if (q.num.empty()) return {{}, constant(q.den.begin()->first.size(), Q(1))};
  Mono common = q.num.begin()->first;
  for (const Poly* p : {&q.num, &q.den})
    for (const auto& [m, c] : *p)
      for (std::size_t i = 0; i < m.size(); ++i) common[i] = std::min(common[i], m[i]);
  if (std::any_of(common.begin(), common.end(), [](unsigned e) { return e > 0; }))
    for (Poly* p : {&q.num, &q.den}) {
      Poly r;
      for (const auto& [m, c] : *p) {
        Mono d = m;
        for (std::size_t i = 0; i < d.size(); ++i) d[i] -= common[i];
        r[d] = c;
      }
      *p = std::move(r);
    }
  if (is_constant(q.den) && constant_of(q.den) != 1) {
    const Q d = constant_of(q.den);
    for (auto& [m, c] : q.num) c /= d;
    q.den = constant(q.den.begin()->first.size(), Q(1));
  }
  return q;
}

Expander::Expander(const formula::Scope& scope, const formula::Instance& instance, std::vector<Quot> env, bool strict,
                   std::string who)
    : scope_(scope), instance_(instance), env_(std::move(env)), strict_(strict), who_(std::move(who)), vars_(env_.size()) {}

void Expander::refuse(const Node& where, const std::string& reason) const {
  throw Unexpandable{formula::print(where), reason};
}

Quot Expander::one() const { return expansion::number(Q(1), vars_); }
Quot Expander::number(const Q& v) const { return expansion::number(v, vars_); }

long Expander::whole(const Node& n) {
  const std::optional<Q> v = fixed_value(scope_, instance_, n, bound_);
  if (!v || v->get_den() != 1 || abs(*v) > 256) refuse(n, "an index or exponent that is no integer of at most 256");
  return v->get_num().get_si();
}

Poly Expander::product(const Poly& a, const Poly& b, const Node& where) {
  work_ += a.size() * b.size();
  if (work_ > kMaxWork) refuse(where, "the expansion takes more than 1000000 products of terms");
  return times(a, b, where);
}

Quot Expander::add(const Quot& a, const Quot& b, int sign, const Node& where) {
  if (a.den == b.den) return tidy({multivariate::plus(a.num, b.num, sign), a.den});
  return tidy({multivariate::plus(product(a.num, b.den, where), product(b.num, a.den, where), sign), product(a.den, b.den, where)});
}
Quot Expander::mul(const Quot& a, const Quot& b, const Node& where) {
  return tidy({product(a.num, b.num, where), product(a.den, b.den, where)});
}
Quot Expander::div(const Quot& a, const Quot& b, const Node& where) {
  if (b.num.empty()) refuse(where, "a division by zero");
  if (strict_ && !(is_constant(b.num) && is_constant(b.den)))
    refuse(where, "a division by a term that is not constant: " + who_ + " needs hypotheses and conjuncts "
                  "that divide by constants only");
  return tidy({product(a.num, b.den, where), product(a.den, b.num, where)});
}

Quot Expander::scalar(const Node& n) {
  if (n.type == Type::integer) {
    const std::optional<Q> v = fixed_value(scope_, instance_, n, bound_);
    if (!v) refuse(n, "an integer that is not fixed per instance");
    return number(*v);
  }
  switch (n.kind) {
    case K::number: return number(n.value);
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
      if (!at) refuse(n, "an index outside the parameter's indices");
      return parameter(*at, n);
    }
    case K::neg: return add(number(Q(0)), scalar(n.args[0]), -1, n);
    case K::add: return add(scalar(n.args[0]), scalar(n.args[1]), 1, n);
    case K::sub: return add(scalar(n.args[0]), scalar(n.args[1]), -1, n);
    case K::mul: return mul(scalar(n.args[0]), scalar(n.args[1]), n);
    case K::div: return div(scalar(n.args[0]), scalar(n.args[1]), n);
    case K::pow: {
      const Quot base = scalar(n.args[0]);
      const long k = whole(n.args[1]);
      Quot r = one();
      for (long i = 0; i < std::labs(k); ++i) r = mul(r, base, n);
      return k < 0 ? div(one(), r, n) : r;
    }
    case K::call:
      if (n.ref == Ref::polynomial) return value_at(named(n.slot), scalar(n.args[0]), n);  // P(t)
      switch (n.builtin) {
        case B::coeff: {
          const PolyS p = polynomial(n.args[0]);
          const long k = whole(n.args[1]);
          return k >= 0 && k < static_cast<long>(p.size()) ? p[static_cast<std::size_t>(k)] : number(Q(0));
        }
        case B::sum: case B::prod: {
          const bool sum = n.builtin == B::sum;
          const long lo = whole(n.args[2]), hi = whole(n.args[3]);
          Quot total = sum ? number(Q(0)) : one();
          bound_.push_back(0);
          for (long k = lo; k <= hi; ++k) {
            bound_.back() = k;
            total = sum ? add(total, scalar(n.args[0]), 1, n) : mul(total, scalar(n.args[0]), n);
          }
          bound_.pop_back();
          return total;
        }
        default: break;
      }
      break;
    default: break;
  }
  refuse(n, "not a term " + who_ + " knows (parameters, numbers, + - * / ^, coeff, sum, prod, P(t))");
}

PolyS Expander::polynomial(const Node& n) {
  if (n.type != Type::polynomial) return trim({scalar(n)});
  switch (n.kind) {
    case K::name:
      if (n.ref == Ref::s) return {number(Q(0)), one()};
      if (n.ref == Ref::polynomial) return named(n.slot);
      if (n.ref == Ref::let) {
        TopLevel top(bound_);
        return polynomial(scope_.lets[n.slot].tree);
      }
      break;
    case K::neg: return combine(PolyS{}, polynomial(n.args[0]), -1, n);
    case K::add: return combine(polynomial(n.args[0]), polynomial(n.args[1]), 1, n);
    case K::sub: return combine(polynomial(n.args[0]), polynomial(n.args[1]), -1, n);
    case K::mul: return multiply(polynomial(n.args[0]), polynomial(n.args[1]), n);
    case K::div: {
      PolyS p = polynomial(n.args[0]);
      const Quot d = scalar(n.args[1]);
      for (Quot& c : p) c = div(c, d, n);
      return trim(std::move(p));
    }
    case K::pow: {
      const long k = whole(n.args[1]);
      if (k < 0) refuse(n, "a negative power of a polynomial");
      const PolyS base = polynomial(n.args[0]);
      PolyS r = {one()};
      for (long i = 0; i < k; ++i) r = multiply(r, base, n);
      return r;
    }
    case K::call:
      if (n.ref == Ref::polynomial) {  // P(Q): the composition, by Horner's rule
        const PolyS p = named(n.slot), q = polynomial(n.args[0]);
        PolyS r;
        for (auto it = p.rbegin(); it != p.rend(); ++it) r = combine(multiply(r, q, n), {*it}, 1, n);
        return r;
      }
      if (n.builtin == B::diff) {
        const PolyS p = polynomial(n.args[0]);
        PolyS d;
        for (std::size_t k = 1; k < p.size(); ++k) d.push_back(mul(p[k], number(Q(static_cast<long>(k))), n));
        return trim(std::move(d));
      }
      if (n.builtin == B::sum || n.builtin == B::prod) {
        const bool sum = n.builtin == B::sum;
        const long lo = whole(n.args[2]), hi = whole(n.args[3]);
        PolyS total = sum ? PolyS{} : PolyS{one()};
        bound_.push_back(0);
        for (long k = lo; k <= hi; ++k) {
          bound_.back() = k;
          total = sum ? combine(total, polynomial(n.args[0]), 1, n) : multiply(total, polynomial(n.args[0]), n);
        }
        bound_.pop_back();
        return total;
      }
      break;
    default: break;
  }
  refuse(n, "not a polynomial " + who_ + " knows (s, named polynomials, + - * ^, P(Q), diff, sum, prod)");
}


const PolyS& Expander::named(std::size_t slot) {
  if (const auto it = polynomials_.find(slot); it != polynomials_.end()) return it->second;
  TopLevel top(bound_);
  PolyS p = polynomial(scope_.polynomials[slot].tree);
  return polynomials_[slot] = std::move(p);
}

Quot Expander::value_at(const PolyS& p, const Quot& t, const Node& n) {
  Quot r = number(Q(0));
  for (auto it = p.rbegin(); it != p.rend(); ++it) r = add(mul(r, t, n), *it, 1, n);
  return r;
}

Quot Expander::parameter(std::size_t index, const Node& n) {
  if (index >= env_.size()) refuse(n, "a parameter outside the instance");
  return env_[index];
}
PolyS Expander::trim(PolyS p) {
  while (!p.empty() && p.back().num.empty()) p.pop_back();
  return p;
}
PolyS Expander::combine(const PolyS& a, const PolyS& b, int sign, const Node& n) {
  PolyS r(std::max(a.size(), b.size()), number(Q(0)));
  for (std::size_t k = 0; k < r.size(); ++k)
    r[k] = add(k < a.size() ? a[k] : number(Q(0)), k < b.size() ? b[k] : number(Q(0)), sign, n);
  return trim(std::move(r));
}
PolyS Expander::multiply(const PolyS& a, const PolyS& b, const Node& n) {
  if (a.empty() || b.empty()) return {};
  PolyS r(a.size() + b.size() - 1, number(Q(0)));
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t j = 0; j < b.size(); ++j) r[i + j] = add(r[i + j], mul(a[i], b[j], n), 1, n);
  return trim(std::move(r));
}

std::vector<Quot> box_environment(const std::vector<Parameter>& parameters) {
  const std::size_t vars = parameters.size();
  std::vector<Quot> out;
  for (std::size_t i = 0; i < vars; ++i)
    out.push_back(parameters[i].lo == parameters[i].hi ? number(parameters[i].lo, vars) : variable(i, vars));
  return out;
}

void for_each_comparison(const formula::Node& n, const formula::Scope& scope, Expander& e, const Comparison& each,
                         const Inequation& inequation, const Predicate& predicate) {
  using K = formula::Node::Kind;
  using formula::Rel;
  constexpr long kMaxConjuncts = 256;
  switch (n.kind) {
    case K::boolean:
      if (n.truth) return;
      break;
    case K::logic_and:
      for (const formula::Node& a : n.args) for_each_comparison(a, scope, e, each, inequation, predicate);
      return;
    case K::name:
      if (n.ref == formula::Ref::let) {
        formula::OutsideSums top(e.bound());
        return for_each_comparison(scope.lets[n.slot].tree, scope, e, each, inequation, predicate);
      }
      break;
    case K::call:
      if (n.builtin == formula::BuiltinId::all) {
        const long lo = e.whole(n.args[2]), hi = e.whole(n.args[3]);
        if (hi - lo >= kMaxConjuncts) throw NoCertificate{"more than 256 conjuncts in " + formula::print(n)};
        e.bound().push_back(0);
        for (long k = lo; k <= hi; ++k) {
          e.bound().back() = k;
          for_each_comparison(n.args[0], scope, e, each, inequation, predicate);
        }
        e.bound().pop_back();
        return;
      }
      if (predicate && n.type == formula::Type::boolean) return predicate(n);
      break;
    case K::chain:
      for (std::size_t i = 0; i + 1 < n.args.size(); ++i) {
        const formula::Node &l = n.args[i], &r = n.args[i + 1];
        if (n.rels[i] == Rel::ne && inequation) {
          inequation(l, r, n);
          continue;
        }
        if (l.type == formula::Type::polynomial || r.type == formula::Type::polynomial)
          throw NoCertificate{"a comparison of polynomials: " + formula::print(n)};
        switch (n.rels[i]) {
          case Rel::lt: each(l, r, true, n); break;
          case Rel::le: each(l, r, false, n); break;
          case Rel::gt: each(r, l, true, n); break;
          case Rel::ge: each(r, l, false, n); break;
          case Rel::eq: case Rel::ne: throw NoCertificate{"an equation or inequation: " + formula::print(n)};
        }
      }
      return;
    default: break;
  }
  throw NoCertificate{"not a conjunction of comparisons of scalars: " + formula::print(n)};
}

}  // namespace stabgeom::proofs::expansion
