#include "proofs/symmetry.hpp"

#include <map>

#include "proofs/expansion.hpp"
#include "proofs/multivariate.hpp"

namespace stabgeom::proofs {
namespace {

using formula::Node;
using K = Node::Kind;
using B = formula::BuiltinId;
using formula::Ref;
using formula::Type;
using TopLevel = formula::OutsideSums;

using multivariate::is_constant;
using Mono = multivariate::Monomial;
using Poly = multivariate::Polynomial;
using expansion::Expander;
using expansion::PolyS;
using expansion::Quot;
using expansion::times;

[[noreturn]] void not_symmetric(const Node& where, const std::string& reason) {
  throw NotSymmetric{formula::print(where), reason};
}

// The monomial c x^e, e in Z^n, with a(x) = m(x) b(x) as quotients; nullopt where there is none.
struct Monomial {
  Q c;
  std::vector<long> e;
};
std::optional<Monomial> ratio(const Quot& a, const Quot& b, const Node& where) {
  const Poly x = times(a.num, b.den, where), y = times(b.num, a.den, where);
  const std::size_t vars = a.den.begin()->first.size();
  if (x.empty() && y.empty()) return Monomial{Q(1), std::vector<long>(vars, 0)};
  if (x.empty() || y.empty() || x.size() != y.size()) return std::nullopt;
  Monomial m{x.rbegin()->second / y.rbegin()->second, std::vector<long>(vars)};
  for (std::size_t i = 0; i < vars; ++i)
    m.e[i] = static_cast<long>(x.rbegin()->first[i]) - static_cast<long>(y.rbegin()->first[i]);
  for (const auto& [mono, c] : y) {
    Mono shifted(vars);
    for (std::size_t i = 0; i < vars; ++i) {
      const long e = static_cast<long>(mono[i]) + m.e[i];
      if (e < 0) return std::nullopt;
      shifted[i] = static_cast<unsigned>(e);
    }
    const auto it = x.find(shifted);
    if (it == x.end() || it->second != c * m.c) return std::nullopt;
  }
  return m;
}

// Where each parameter lies on the proof's domain D.
struct Sign {
  bool positive = false, negative = false;
  bool nonzero() const { return positive || negative; }
};

class Checker {
 public:
  Checker(const formula::Scope& scope, const formula::Instance& instance, const std::vector<Parameter>& parameters,
          const Scaling* scaling, const std::vector<Image>& images)
      : scope_(scope), instance_(instance), parameters_(parameters), images_(images) {
    const std::size_t vars = parameters.size();
    for (std::size_t i = 0; i < vars; ++i) {
      const Parameter& p = parameters[i];
      const bool scaled = scaling && scaling->weights.size() == vars && scaling->weights[i] != 0;
      Sign s;
      if (scaled) {
        const OrbitRange r = orbit_of(p.lo, p.hi);
        s.positive = r.has_lo && r.lo_open && !r.has_hi;
        s.negative = r.has_hi && r.hi_open && !r.has_lo;
      } else {
        s.positive = p.lo > 0;
        s.negative = p.hi < 0;
      }
      signs_.push_back(s);
      scaled_.push_back(scaled);
      fixed_.push_back(!scaled && p.lo == p.hi);
      at_x_.push_back(fixed_.back() ? expansion::number(p.lo, vars) : expansion::variable(i, vars));
    }
  }

  Symmetry check(const std::vector<const Node*>& hypotheses, const std::vector<Conjunct>& conjuncts) {
    // sigma's images, in terms of x, and D kept.
    Expander plain(scope_, instance_, at_x_, false, "the symmetry check");
    std::vector<Quot> at_sigma = at_x_;
    for (std::size_t i = 0; i < images_.size() && i < at_sigma.size(); ++i) {
      if (!images_[i].tree) continue;
      plain.bound() = {images_[i].index};
      at_sigma[i] = plain.scalar(*images_[i].tree);
      plain.bound().clear();
      keeps_domain(i, at_sigma[i], *images_[i].tree);
    }
    Expander x(scope_, instance_, at_x_, true, "the symmetry check"), sx(scope_, instance_, at_sigma, true, "the symmetry check");
    for (const Node* h : hypotheses) hypothesis(*h, x, sx);
    Symmetry out;
    std::vector<std::pair<Quot, Quot>> gaps;  // per conjunct: R - L at x and at sigma(x)
    std::vector<Rel> rels;
    for (const Conjunct& c : conjuncts) {
      const Node& n = comparison(*c.tree);
      x.bound() = c.bound;
      sx.bound() = c.bound;
      gaps.push_back({gap(n, x), gap(n, sx)});
      rels.push_back(n.rels[0]);
    }
    for (std::size_t j = 0; j < conjuncts.size(); ++j) {
      bool found = false;
      for (std::size_t k = 0; k < conjuncts.size() && !found; ++k) {
        if (rels[k] != rels[j]) continue;
        const std::optional<Monomial> m = ratio(gaps[k].second, gaps[j].first, *conjuncts[j].tree);
        if (m && positive(*m)) {
          out.image.push_back(k);
          out.factor.push_back(text(*m));
          found = true;
        }
      }
      if (!found)
        not_symmetric(*conjuncts[j].tree, "no conjunct at sigma(x) is a positive monomial times this one at x (conjunct " +
                                              std::to_string(j) + ")");
    }
    return out;
  }

 private:
  using Rel = formula::Rel;
  const formula::Scope& scope_;
  const formula::Instance& instance_;
  const std::vector<Parameter>& parameters_;
  const std::vector<Image>& images_;
  std::vector<Sign> signs_;
  std::vector<bool> scaled_, fixed_;
  std::vector<Quot> at_x_;

  std::string range_text(std::size_t i) const {
    if (scaled_[i]) return signs_[i].positive ? "(0, oo) (its orbits)" : "its orbits";
    return "[" + stabgeom::to_string(parameters_[i].lo) + ", " + stabgeom::to_string(parameters_[i].hi) + "]";
  }

  // A polynomial with coefficients of one sign in variables positive on D: that sign on D.
  int sign_of(const Poly& p) const {
    int s = 0;
    for (const auto& [m, c] : p) {
      for (std::size_t i = 0; i < m.size(); ++i)
        if (m[i] && !signs_[i].positive) return 0;
      const int t = c > 0 ? 1 : -1;
      if (s && s != t) return 0;
      s = t;
    }
    return s;
  }

  void keeps_domain(std::size_t i, const Quot& image, const Node& where) const {
    const std::size_t vars = at_x_.size();
    if (image.den == at_x_[i].den && image.num == at_x_[i].num) return;  // itself
    // Another parameter of the same range (a permutation of like parameters).
    if (multivariate::is_one(image.den) && image.num.size() == 1 && image.num.begin()->second == 1) {
      const Mono& m = image.num.begin()->first;
      std::size_t degree = 0, j = 0;
      for (std::size_t v = 0; v < vars; ++v)
        if (m[v]) degree += m[v], j = v;
      if (degree == 1 && m[j] == 1 && scaled_[j] == scaled_[i] && parameters_[j].lo == parameters_[i].lo &&
          parameters_[j].hi == parameters_[i].hi && parameters_[j].integer == parameters_[i].integer)
        return;
    }
    if (scaled_[i] && signs_[i].positive && sign_of(image.num) * sign_of(image.den) > 0) return;  // D: (0, oo)
    not_symmetric(where, "the image of " + parameters_[i].name + " is not shown to stay in its domain " + range_text(i) +
                             " (it must be the parameter itself, one of the same range, or, for a scaled parameter whose "
                             "orbits are (0, oo), a quotient of polynomials with positive coefficients in positive parameters)");
  }

  bool positive(const Monomial& m) const {
    if (m.c <= 0) return false;
    for (std::size_t i = 0; i < m.e.size(); ++i) {
      if (m.e[i] == 0 || fixed_[i]) continue;
      if (!signs_[i].nonzero()) return false;
      if (m.e[i] % 2 != 0 && !signs_[i].positive) return false;
    }
    return true;
  }
  bool nonzero(const Monomial& m) const {
    if (m.c == 0) return false;
    for (std::size_t i = 0; i < m.e.size(); ++i)
      if (m.e[i] != 0 && !fixed_[i] && !signs_[i].nonzero()) return false;
    return true;
  }

  std::string text(const Monomial& m) const {
    std::string up, down;
    for (std::size_t i = 0; i < m.e.size(); ++i) {
      if (m.e[i] == 0 || fixed_[i]) continue;
      const long e = std::labs(m.e[i]);
      std::string& side = m.e[i] > 0 ? up : down;
      side += (side.empty() ? "" : "*") + parameters_[i].name + (e > 1 ? "^" + std::to_string(e) : "");
    }
    std::string c = stabgeom::to_string(m.c);
    if (up.empty()) up = c;
    else if (m.c != 1) up = c + "*" + up;
    return down.empty() ? up : up + "/" + (down.find('*') == std::string::npos ? down : "(" + down + ")");
  }

  static const Node& comparison(const Node& n) {
    if (n.kind == K::chain && n.args.size() == 2 && n.args[0].type != Type::polynomial && n.args[1].type != Type::polynomial)
      return n;
    not_symmetric(n, "a conjunct that is not one comparison of two scalars (L < R, L <= R, ...)");
  }
  static Quot gap(const Node& chain, Expander& e) {
    return e.add(e.scalar(chain.args[1]), e.scalar(chain.args[0]), -1, chain);
  }

  void hypothesis(const Node& n, Expander& x, Expander& sx) {
    switch (n.kind) {
      case K::boolean: return;
      case K::logic_and:
        for (const Node& a : n.args) hypothesis(a, x, sx);
        return;
      case K::name:
        if (n.ref == Ref::let) {
          TopLevel tx(x.bound()), ts(sx.bound());
          return hypothesis(scope_.lets[n.slot].tree, x, sx);
        }
        break;
      case K::chain:
        for (std::size_t i = 0; i + 1 < n.args.size(); ++i) {
          const Node &l = n.args[i], &r = n.args[i + 1];
          if (l.type == Type::polynomial || r.type == Type::polynomial)
            not_symmetric(n, "a comparison of polynomials (the symmetry check knows comparisons of scalars)");
          const Quot a = sx.add(sx.scalar(r), sx.scalar(l), -1, n), b = x.add(x.scalar(r), x.scalar(l), -1, n);
          const std::optional<Monomial> m = ratio(a, b, n);
          if (!m || !positive(*m)) not_symmetric(n, "this hypothesis at sigma(x) is not a positive monomial times itself at x");
        }
        return;
      case K::call:
        if (n.builtin == B::stable) return stable(n, x, sx);
        break;
      default: break;
    }
    not_symmetric(n, "not a hypothesis the symmetry check knows (comparisons, stable(Q), and)");
  }

  // stable(Q): Q(sigma x) is m(x) Q(x) or m(x) times Q(x) reversed.
  void stable(const Node& n, Expander& x, Expander& sx) {
    const PolyS p = x.polynomial(n.args[0]), q = sx.polynomial(n.args[0]);
    auto same = [&](bool reversed) {
      if (p.size() != q.size() || p.empty()) return false;
      std::optional<Monomial> m;
      for (std::size_t k = 0; k < p.size(); ++k) {
        const Quot& a = q[k];
        const Quot& b = p[reversed ? p.size() - 1 - k : k];
        if (a.num.empty() != b.num.empty()) return false;
        if (a.num.empty()) continue;
        const std::optional<Monomial> r = ratio(a, b, n);
        if (!r || (m && (r->c != m->c || r->e != m->e))) return false;
        m = r;
      }
      return m && nonzero(*m);
    };
    if (same(false)) return;
    if (!same(true))
      not_symmetric(n, "the coefficients of the polynomial at sigma(x) are not one monomial times its coefficients at x, "
                       "in order or reversed");
    const Quot& top = p.back();
    const bool top_nonzero = (is_constant(top.num) && is_constant(top.den)) || sign_of(top.num) * sign_of(top.den) != 0;
    if (!top_nonzero)
      not_symmetric(n, "its reversal has the reciprocal roots only where its top coefficient does not vanish, which is not "
                       "shown on the domain");
  }
};

}  // namespace

Symmetry check_symmetry(const formula::Scope& scope, const formula::Instance& instance,
                        const std::vector<Parameter>& parameters, const Scaling* scaling,
                        const std::vector<Image>& images, const std::vector<const formula::Node*>& hypotheses,
                        const std::vector<Conjunct>& conjuncts) {
  try {
    return Checker(scope, instance, parameters, scaling, images).check(hypotheses, conjuncts);
  } catch (const expansion::Unexpandable& u) {
    throw NotSymmetric{u.term, u.reason};
  }
}

std::optional<std::size_t> proof_source(const Symmetry& s, std::size_t j, const std::vector<bool>& proved) {
  std::size_t k = j;
  for (std::size_t step = 0; step < s.image.size(); ++step) {
    if (k >= s.image.size()) return std::nullopt;
    k = s.image[k];
    if (k == j) return std::nullopt;
    if (k < proved.size() && proved[k]) return k;
  }
  return std::nullopt;
}

}  // namespace stabgeom::proofs
