#include "proofs/hermite.hpp"

#include <algorithm>
#include <bit>
#include <cctype>
#include <stdexcept>
#include <tuple>
#include <utility>

#include "proofs/expansion.hpp"

namespace stabgeom::proofs {
namespace hermite {
namespace {

constexpr std::size_t kMaxOrder = 16;
constexpr std::size_t kMaxTerms = 20000;
constexpr std::size_t kMaxWork = 50'000'000;  // products of terms in one matrix's minors: a bound on the time

}  // namespace

std::pair<std::vector<Poly>, std::vector<Poly>> hermite_biehler_parts(const std::vector<Poly>& a) {
  std::pair<std::vector<Poly>, std::vector<Poly>> uv;
  for (std::size_t k = 0; k < a.size(); ++k)
    (k % 2 == 0 ? uv.first : uv.second).push_back((k / 2) % 2 == 0 ? a[k] : multivariate::plus({}, a[k], -1));
  return uv;
}

std::optional<Q> multiple_of(const Poly& p, const Poly& q) {
  if (p.empty() || q.empty() || p.size() != q.size() || p.rbegin()->first != q.rbegin()->first) return std::nullopt;
  const Q c = p.rbegin()->second / q.rbegin()->second;
  for (auto i = p.begin(), k = q.begin(); i != p.end(); ++i, ++k)
    if (i->first != k->first || i->second != c * k->second) return std::nullopt;
  return c;
}

Matrix bezout(const std::vector<Poly>& f, const std::vector<Poly>& g) {
  const std::size_t len = std::max(f.size(), g.size());
  const std::size_t m = len == 0 ? 0 : len - 1;
  auto at = [](const std::vector<Poly>& p, std::size_t i) { return i < p.size() ? p[i] : Poly{}; };
  Matrix b(m, std::vector<Poly>(m));
  // f(x) g(y) - f(y) g(x) = sum over p > q of (f_p g_q - f_q g_p) (x^p y^q - x^q y^p), and
  // (x^p y^q - x^q y^p) / (x - y) = sum over r < p - q of x^(q + r) y^(p - 1 - r).
  for (std::size_t p = 1; p < len; ++p)
    for (std::size_t q = 0; q < p; ++q) {
      const Poly c = multivariate::plus(multivariate::times(at(f, p), at(g, q)), multivariate::times(at(f, q), at(g, p)), -1);
      if (c.empty()) continue;
      for (std::size_t r = 0; r < p - q; ++r) b[q + r][p - 1 - r] = multivariate::plus(b[q + r][p - 1 - r], c, 1);
    }
  return b;
}

std::vector<Poly> leading_minors(const Matrix& a) {
  const std::size_t n = a.size();
  if (n > kMaxOrder) throw std::length_error("a matrix of order " + std::to_string(n) + " (at most 16)");
  // minors[S]: the determinant of rows 0 ... |S| - 1 and the columns in the set S.
  std::vector<Poly> minors(std::size_t{1} << n);
  std::size_t vars = 0;  // the entries' number of variables
  for (const auto& row : a)
    for (const Poly& e : row)
      if (!e.empty()) vars = e.begin()->first.size();
  minors[0] = multivariate::constant(vars, 1);
  std::vector<Poly> out;
  std::size_t work = 0;
  // Level by level: every set of `rows` columns from the sets of rows - 1 columns.
  for (std::size_t rows = 1; rows <= n; ++rows) {
    for (std::size_t s = 1; s < minors.size(); ++s) {
      if (static_cast<std::size_t>(std::popcount(s)) != rows) continue;
      Poly det;
      std::size_t position = 0;  // of column c among the columns of s
      for (std::size_t c = 0; c < n; ++c) {
        if (!(s >> c & 1)) continue;
        const std::size_t rest = s & ~(std::size_t{1} << c);
        const Poly& entry = a[rows - 1][c];
        if (!entry.empty() && !minors[rest].empty()) {
          work += entry.size() * minors[rest].size();
          if (work > kMaxWork) throw std::length_error("minors past 50 million products of terms");
          det = multivariate::plus(det, multivariate::times(entry, minors[rest]), (rows - 1 + position) % 2 == 0 ? 1 : -1);
        }
        ++position;
      }
      if (det.size() > kMaxTerms) throw std::length_error("a minor of more than 20000 terms");
      minors[s] = std::move(det);
    }
    out.push_back(minors[(std::size_t{1} << rows) - 1]);
  }
  return out;
}

std::vector<Poly> hurwitz_determinants(const std::vector<Poly>& a, std::size_t up_to) {
  const std::size_t d = a.empty() ? 0 : a.size() - 1;
  const std::size_t order = std::min(d, up_to);
  // H[i][k] = a(d - 2k + i - 1) (0-based i, k; zero outside 0 ... d): the rows
  // a(d-1) a(d-3) ..., ad a(d-2) ..., 0 a(d-1) ..., ...
  Matrix h(order, std::vector<Poly>(order));
  for (std::size_t i = 0; i < order; ++i)
    for (std::size_t k = 0; k < order; ++k) {
      const long index = static_cast<long>(d) - 2 * static_cast<long>(k) + static_cast<long>(i) - 1;
      if (index >= 0 && index <= static_cast<long>(d)) h[i][k] = a[static_cast<std::size_t>(index)];
    }
  return leading_minors(h);
}

std::vector<Poly> hermite_biehler_roots(std::size_t d, const Poly& lead, const Poly& next, std::size_t vars) {
  std::vector<Poly> root;  // r_1 < r_2 < ... < r_(d-1)
  Poly sum;
  for (std::size_t j = 0; j + 1 < d; ++j) {
    multivariate::Monomial m(vars, 0);
    m[j] = 1;
    sum = multivariate::plus(sum, Poly{{m, Q(1)}}, 1);
    root.push_back(sum);
  }
  // c prod (x + r) over every other root from `first` (ascending coefficients).
  auto product = [&](std::size_t first, const Poly& c) {
    std::vector<Poly> p{c};
    for (std::size_t j = first; j < root.size(); j += 2) {
      std::vector<Poly> q(p.size() + 1);
      for (std::size_t k = 0; k < p.size(); ++k) {
        q[k + 1] = multivariate::plus(q[k + 1], p[k], 1);
        q[k] = multivariate::plus(q[k], multivariate::times(root[j], p[k]), 1);
      }
      p = std::move(q);
    }
    return p;
  };
  const bool even = d % 2 == 0;  // E leads with s^d where d is even, O where it is odd
  const std::vector<Poly> e = product(0, even ? lead : next), o = product(1, even ? next : lead);
  std::vector<Poly> a(d + 1);
  for (std::size_t k = 0; k < e.size(); ++k) a[2 * k] = e[k];
  for (std::size_t k = 0; k < o.size(); ++k) a[2 * k + 1] = o[k];
  return a;
}

std::optional<std::string> definite_by_hurwitz(const Matrix& b, const std::vector<Poly>& hurwitz, std::string* why,
                                               std::vector<std::size_t>* indices) {
  const std::size_t m = b.size();
  auto refuse = [&](const std::string& reason) -> std::optional<std::string> {
    if (why) *why = reason;
    return std::nullopt;
  };
  if (m == 0) return refuse("the Bezout matrix is empty");
  for (std::size_t i = 0; i < m; ++i)
    for (std::size_t k = 0; k < i; ++k)
      if (b[i][k] != b[k][i]) return refuse("the matrix is not symmetric");
  std::string first;
  for (const bool trailing : {true, false}) {
    Matrix chain = b;
    if (trailing)
      for (std::size_t i = 0; i < m; ++i)
        for (std::size_t k = 0; k < m; ++k) chain[i][k] = b[m - 1 - i][m - 1 - k];
    const std::vector<Poly> minors = leading_minors(chain);
    std::string words;
    std::vector<std::size_t> chain_indices;
    std::size_t k = 0;
    for (; k < m; ++k) {
      std::optional<std::string> term;
      for (std::size_t j = 0; j < hurwitz.size() && !term; ++j)
        if (const std::optional<Q> c = multiple_of(minors[k], hurwitz[j]); c && *c > 0) {
          term = (*c == 1 ? "" : to_string(*c) + " ") + "Delta(" + std::to_string(j + 1) + ")";
          chain_indices.push_back(j + 1);
        }
      if (!term) break;
      words += (words.empty() ? "" : ", ") + *term;
    }
    if (k == m) {
      if (indices) *indices = chain_indices;
      return std::string(trailing ? "trailing" : "leading") + " principal minors " + words;
    }
    if (first.empty())
      first = "its " + std::string(trailing ? "trailing" : "leading") + " principal minor of order " + std::to_string(k + 1) +
              " is no positive multiple of a Hurwitz determinant";
  }
  return refuse(first);
}

std::optional<std::string> lienard_chipart_chain(std::size_t d, const Q& lead, std::string* why) {
  auto refuse = [&](const std::string& reason) -> std::optional<std::string> {
    if (why) *why = reason;
    return std::nullopt;
  };
  if (d < 2 || lead <= 0) return refuse("no generic polynomial of degree " + std::to_string(d) + " with that leading coefficient");
  std::vector<Poly> a;  // c0 ... c(d-1) the variables, cd = lead
  for (std::size_t k = 0; k < d; ++k) {
    multivariate::Monomial m(d, 0);
    m[k] = 1;
    a.push_back(Poly{{m, Q(1)}});
  }
  a.push_back(multivariate::constant(d, lead));
  const auto [u, v] = hermite_biehler_parts(a);
  std::vector<std::size_t> chain;
  std::string reason;
  const std::optional<std::string> words = definite_by_hurwitz(bezout(v, u), hurwitz_determinants(a), &reason, &chain);
  if (!words) return refuse("the generic polynomial's Bezout matrix: " + reason);
  std::vector<std::size_t> expected;  // ascending: ..., Delta(d - 3), Delta(d - 1)
  for (std::size_t j = 2 - (d - 1) % 2; j < d; j += 2) expected.push_back(j);
  std::sort(chain.begin(), chain.end());
  if (chain != expected) return refuse("the generic polynomial's chain is not Delta(d - 1), Delta(d - 3), ...");
  return words;
}

}  // namespace hermite

namespace {

using formula::Node;
using K = Node::Kind;
using B = formula::BuiltinId;
using formula::Ref;
using formula::Type;
using TopLevel = formula::OutsideSums;
using expansion::Expander;
using expansion::Quot;
using hermite::Matrix;
using hermite::Poly;

using expansion::NoCertificate;

// A Bezout matrix of a stable hypothesis and what its certificate needs.
struct Form {
  Matrix b;
  std::vector<bool> free_of;  // per parameter: whether no entry of b involves it
  std::optional<std::optional<std::string>> definite;  // computed once
  std::string indefinite;     // why not, where it is not
};

// A polynomial that a hypothesis says is stable, and what its certificate needs.
struct Stable {
  std::string name;          // the hypothesis as written: "stable(P)"
  std::string p;             // its polynomial as written: "P", or "(P + s)"
  std::vector<Poly> a;       // its coefficients a0 ... ad in the parameters
  std::vector<Poly> u, v;    // U(x) = a0 - a2 x + ..., V(x) = a1 - a3 x + ... (ascending)
  std::vector<Poly> xv;      // x V(x)
  Form hermite;              // the Bezout matrix of V and U
  Form rate;                 // the Bezout matrix of x V and U: the even part of the rate in omega
  std::vector<bool> a_free_of;  // per parameter: whether no coefficient involves it
  bool region = false;       // not region_empty(P): P at some stable point of its plane, whose two
                             // coordinates are variables after the parameters (over_roots only)
};

// c with f == c g coefficient by coefficient (lists of polynomials in s, ascending), c != 0.
std::optional<Q> list_multiple(std::vector<Poly> f, std::vector<Poly> g) {
  while (!f.empty() && f.back().empty()) f.pop_back();
  while (!g.empty() && g.back().empty()) g.pop_back();
  if (f.empty() || f.size() != g.size()) return std::nullopt;
  std::optional<Q> c;
  for (std::size_t k = 0; k < f.size(); ++k) {
    if (f[k].empty() != g[k].empty()) return std::nullopt;
    if (f[k].empty()) continue;
    const std::optional<Q> here = hermite::multiple_of(f[k], g[k]);
    if (!here || (c && *c != *here)) return std::nullopt;
    c = here;
  }
  return c;
}

class Certifier {
 public:
  Certifier(const Statement& s, const std::vector<Parameter>& parameters)
      : statement_(s), parameters_(parameters), expander_(*s.scope, *s.instance, expansion::box_environment(parameters), false, "the Hermite certificate") {}

  HermiteCertificate certify() {
    for (const Node* h : statement_.hypotheses) hypothesis(*h);
    if (stable_.empty() && regions_.empty())
      throw NoCertificate{"no hypothesis says stable(P) of a polynomial P of degree 2 or more with a positive constant leading coefficient"};
    expansion::for_each_comparison(
        *statement_.conclusion, *statement_.scope, expander_,
        [this](const Node& low, const Node& high, bool, const Node& chain) { gap(low, high, chain); },
        [this](const Node& l, const Node& r, const Node& chain) { inequation(l, r, chain); },
        [this](const Node& call) { predicate(call); });
    if (out_.gaps == 0 && out_.predicates == 0) throw NoCertificate{"the conclusion has nothing to certify"};
    out_.text = text();
    return out_;
  }

 private:
  const Statement& statement_;
  const std::vector<Parameter>& parameters_;
  Expander expander_;
  std::vector<Stable> stable_;
  std::vector<Stable> regions_;  // over_roots' only: their coefficients have two more variables
  HermiteCertificate out_;
  std::size_t forms_ = 0, rates_ = 0, coefficients_ = 0;  // comparisons certified, by kind
  std::string first_;        // the first form's certificate in words
  std::string first_rate_;   // the first rate's
  std::string stable_name_;  // the first certificate's stable polynomial
  std::string roots_;        // the root predicates certified, as written
  std::string roots_of_;     // the first one's hypothesis and B's chain
  bool positive_roots_ = false, interlaced_ = false, shifted_ = false;  // which steps the predicates take
  std::string segments_;     // the stable(R) certified as segments, as written
  std::string segment_of_;   // the first one's polynomials, parameter and chains
  std::string roots_gaps_;   // the conjuncts certified over Hermite-Biehler's root gaps, as written
  std::string roots_gaps_of_;  // the first one's stable hypothesis and what was positive
  std::size_t roots_gaps_terms_ = 0;  // the most terms of one polynomial shown positive there
  std::size_t roots_gaps_predicates_ = 0, roots_gaps_comparisons_ = 0;

  // The quotient as a polynomial, where its denominator is a nonzero constant.
  static std::optional<Poly> polynomial(const Quot& q) {
    if (!multivariate::is_constant(q.den) || q.den.empty()) return std::nullopt;
    const Q d = q.den.begin()->second;
    Poly p;
    for (const auto& [m, c] : q.num) p.emplace(m, c / d);
    return p;
  }

  void hypothesis(const Node& n) {
    if (n.kind == K::logic_and) {
      for (const Node& a : n.args) hypothesis(a);
    } else if (n.kind == K::name && n.ref == Ref::let) {
      TopLevel top(expander_.bound());
      hypothesis(statement_.scope->lets[n.slot].tree);
    } else if (n.kind == K::call && n.builtin == B::stable && n.args.size() == 1 && n.args[0].type == Type::polynomial) {
      try {
        add_stable(n, expander_.polynomial(n.args[0]));
      } catch (const expansion::Unexpandable&) {
        // a hypothesis that does not expand gives no B; the conclusion may still use another
      }
    } else if (n.kind == K::logic_not && n.args.size() == 1 && n.args[0].kind == K::call && n.args[0].builtin == B::region_empty &&
               n.args[0].args.size() == 1 && n.args[0].args[0].type == Type::polynomial && !formula::gamma_argument(n.args[0])) {
      try {
        add_region(n, expander_.polynomial(n.args[0].args[0]));
      } catch (const expansion::Unexpandable&) {
      }
    }
  }

  // not region_empty(P) on a [plane] of P's coefficients (i, j): some (k1, k2) makes P, with
  // those two coefficients replaced by them, stable. Its coefficients, with k1 and k2 as two
  // variables after the parameters, are a stable polynomial's at every point where the
  // hypothesis holds (for some value of k1, k2), which is all that over_roots needs.
  void add_region(const Node& n, const expansion::PolyS& p) {
    if (!statement_.plane || !statement_.plane->axes) return;
    const auto [i, j] = *statement_.plane->axes;
    Stable s;
    s.name = formula::print(n);
    s.p = printed(n.args[0].args[0]);
    s.region = true;
    const std::size_t vars = parameters_.size();
    for (const Quot& q : p) {
      const std::optional<Poly> c = polynomial(q);
      if (!c) return;
      Poly wide;  // in the parameters and k1, k2
      for (const auto& [m, x] : *c) {
        multivariate::Monomial w = m;
        w.resize(vars + 2, 0);
        wide.emplace(w, x);
      }
      s.a.push_back(std::move(wide));
    }
    while (!s.a.empty() && s.a.back().empty()) s.a.pop_back();
    if (i < 0 || j < 0 || static_cast<std::size_t>(std::max(i, j)) + 1 >= s.a.size() || s.a.size() < 3 ||
        !multivariate::is_constant(s.a.back()) || s.a.back().begin()->second <= 0)
      return;
    for (const auto& [axis, slot] : {std::pair{i, vars}, std::pair{j, vars + 1}}) {
      multivariate::Monomial m(vars + 2, 0);
      m[slot] = 1;
      s.a[static_cast<std::size_t>(axis)] = Poly{{m, Q(1)}};
    }
    regions_.push_back(std::move(s));
  }

  Form form_of(Matrix b) const {
    Form f;
    f.b = std::move(b);
    f.free_of.assign(parameters_.size(), true);
    for (const auto& row : f.b)
      for (const Poly& e : row)
        for (const auto& [m, c] : e)
          for (std::size_t i = 0; i < m.size(); ++i)
            if (m[i] != 0) f.free_of[i] = false;
    return f;
  }

  void add_stable(const Node& n, const expansion::PolyS& p) {
    Stable s;
    s.name = formula::print(n);
    s.p = printed(n.args[0]);
    for (const Quot& q : p) {
      const std::optional<Poly> c = polynomial(q);
      if (!c) return;
      s.a.push_back(*c);
    }
    if (s.a.size() < 3 || !multivariate::is_constant(s.a.back()) || s.a.back().empty() || s.a.back().begin()->second <= 0) return;
    std::tie(s.u, s.v) = hermite::hermite_biehler_parts(s.a);
    s.xv.push_back(Poly{});
    s.xv.insert(s.xv.end(), s.v.begin(), s.v.end());
    s.hermite = form_of(hermite::bezout(s.v, s.u));
    s.rate = form_of(hermite::bezout(s.xv, s.u));
    s.a_free_of = form_of({s.a}).free_of;
    stable_.push_back(std::move(s));
  }

  // v(x)^T b v(x) with x the variable i, in b's variables and `extra` more (s, for a
  // comparison of polynomials in s); `shift` more powers of x (x v(x)^T b v(x)).
  static Poly form(const Matrix& b, std::size_t i, std::size_t extra, unsigned shift = 0) {
    Poly out;
    for (std::size_t r = 0; r < b.size(); ++r)
      for (std::size_t k = 0; k < b.size(); ++k)
        for (const auto& [m, c] : b[r][k]) {
          multivariate::Monomial shifted = m;
          shifted.resize(m.size() + extra, 0);
          shifted[i] += static_cast<unsigned>(r + k) + shift;
          Q& x = out[shifted];
          x += c;
          if (x == 0) out.erase(shifted);
        }
    return out;
  }

  // Whether the form's B is positive definite where P is stable, with the chain in words.
  const std::optional<std::string>& definite(Form& f, const Stable& s) {
    if (!f.definite) {
      try {
        f.definite = hermite::definite_by_hurwitz(f.b, hermite::hurwitz_determinants(s.a), &f.indefinite);
      } catch (const std::length_error& e) {
        f.definite = std::optional<std::string>{};
        f.indefinite = e.what();
      }
    }
    return *f.definite;
  }

  // R - L of scalars, as a polynomial in the parameters.
  Poly scalar_gap(const Node& low, const Node& high, const Node& where) {
    const std::optional<Poly> g = polynomial(expander_.add(expander_.scalar(high), expander_.scalar(low), -1, where));
    if (!g) throw NoCertificate{"the gap of " + formula::print(where) + " has a denominator that is not constant"};
    return *g;
  }

  // L < R or L <= R: R - L is a positive multiple of the form in a parameter.
  void gap(const Node& low, const Node& high, const Node& where) { match(scalar_gap(low, high, where), where, false, false); }

  // L != R: R - L a nonzero multiple of the form, in a parameter (scalars) or in s
  // (polynomials, coefficient by coefficient): it is then nowhere zero, or not the zero
  // polynomial.
  void inequation(const Node& l, const Node& r, const Node& where) {
    if (l.type != Type::polynomial && r.type != Type::polynomial) return match(scalar_gap(l, r, where), where, true, false);
    // A scalar beside a polynomial is a constant polynomial.
    auto in_s = [&](const Node& n) { return n.type == Type::polynomial ? expander_.polynomial(n) : expansion::PolyS{expander_.scalar(n)}; };
    const expansion::PolyS a = in_s(l), b = in_s(r);
    const Quot zero = expander_.number(Q(0));
    Poly g;  // in the parameters and s, the last variable
    for (std::size_t k = 0; k < std::max(a.size(), b.size()); ++k) {
      const std::optional<Poly> c = polynomial(expander_.add(k < b.size() ? b[k] : zero, k < a.size() ? a[k] : zero, -1, where));
      if (!c) throw NoCertificate{"a coefficient of " + formula::print(where) + " has a denominator that is not constant"};
      for (const auto& [m, x] : *c) {
        multivariate::Monomial with_s = m;
        with_s.push_back(static_cast<unsigned>(k));
        g.emplace(with_s, x);
      }
    }
    match(g, where, true, true);
  }

  void certified(bool inequation, std::size_t order) {
    ++out_.gaps;
    out_.inequations += inequation ? 1 : 0;
    out_.order = std::max(out_.order, order);
  }

  static std::string powers(const std::string& x, std::size_t m) {
    return m == 1 ? "(1)" : m == 2 ? "(1, " + x + ")" : "(1, " + x + ", ..., " + x + "^" + std::to_string(m - 1) + ")";
  }

  // Whether g (in the parameters, and s last where in_s) is c v(x)^T B v(x) for a stable
  // hypothesis's B, x a parameter (or s) that B does not involve, c > 0 (c != 0 where
  // any_sign), and B positive definite; else, of scalars, c times a coefficient of a stable
  // polynomial, or c times the rate of P(j omega) at omega^2 = x >= 0.
  void match(const Poly& g, const Node& where, bool any_sign, bool in_s) {
    if (g.empty()) throw NoCertificate{"the gap of " + formula::print(where) + " is identically zero"};
    std::string seen;
    auto sign_ok = [&](const std::optional<Q>& c) { return c && (*c > 0 || any_sign); };
    for (Stable& s : stable_)
      for (std::size_t i = in_s ? parameters_.size() : 0; i < parameters_.size() + (in_s ? 1 : 0); ++i) {
        if (!in_s && (!s.hermite.free_of[i] || parameters_[i].lo == parameters_[i].hi)) continue;
        const std::optional<Q> multiple = hermite::multiple_of(g, form(s.hermite.b, i, in_s ? 1 : 0));
        if (!sign_ok(multiple)) continue;
        const Q c = *multiple;
        const std::string x = in_s ? std::string("s") : parameters_[i].name;
        const std::optional<std::string>& chain = definite(s.hermite, s);
        if (!chain) {
          seen = "its gap is Hermite's form of " + s.name + " in " + x + ", but the Bezout matrix's " + s.hermite.indefinite;
          continue;
        }
        certified(any_sign, s.hermite.b.size());
        ++forms_;
        if (first_.empty()) {
          const std::string m = std::to_string(s.hermite.b.size());
          first_ = "c = " + to_string(c) + ", x the " + (in_s ? std::string("variable s") : "parameter " + x) +
                   ", v(x) = " + powers(x, s.hermite.b.size()) + " and B the " + m + " x " + m +
                   " Bezout matrix of V and U, where " + s.p + "(j omega) = U(omega^2) + j omega V(omega^2) for the hypothesis " +
                   s.name + "; B's " + *chain + " of " + s.p + " are positive since " + s.p + " is stable (Hurwitz's criterion)";
          if (stable_name_.empty()) stable_name_ = s.p;
        }
        return;
      }
    if (!in_s) {
      // A coefficient of a stable polynomial: positive (Stodola's condition).
      for (const Stable& s : stable_)
        for (const Poly& a : s.a)
          if (sign_ok(hermite::multiple_of(g, a))) {
            certified(any_sign, 0);
            ++coefficients_;
            if (stable_name_.empty()) stable_name_ = s.p;
            return;
          }
      // The rate v'u - vu' of P(j omega) = u + j v at omega^2 = x: e(x)^T B0 e(x) + x e(x)^T B e(x).
      for (Stable& s : stable_)
        for (std::size_t i = 0; i < parameters_.size(); ++i) {
          if (!s.hermite.free_of[i] || !s.rate.free_of[i] || parameters_[i].lo < 0 || parameters_[i].lo == parameters_[i].hi) continue;
          const std::optional<Q> multiple =
              hermite::multiple_of(g, multivariate::plus(form(s.rate.b, i, 0), form(s.hermite.b, i, 0, 1), 1));
          if (!sign_ok(multiple)) continue;
          const std::string& x = parameters_[i].name;
          const std::optional<std::string>& chain0 = definite(s.rate, s);
          const std::optional<std::string>& chain = definite(s.hermite, s);
          if (!chain0 || !chain) {
            seen = "its gap is the rate of " + s.p + "(j omega) at omega^2 = " + x + ", but a Bezout matrix's " +
                   (chain0 ? s.hermite.indefinite : s.rate.indefinite);
            continue;
          }
          certified(any_sign, s.rate.b.size());
          ++rates_;
          if (first_rate_.empty()) {
            const std::string m0 = std::to_string(s.rate.b.size()), m = std::to_string(s.hermite.b.size());
            first_rate_ = "c = " + to_string(*multiple) + ", x the parameter " + x + " (>= 0 on the box), e(x) = (1, " + x +
                          ", ...), B0 the " + m0 + " x " + m0 + " Bezout matrix of x V and U and B the " + m + " x " + m +
                          " one of V and U of " + s.p + " (the rate v'u - vu' of " + s.p +
                          "(j omega) = u + j v at omega^2 = x); B0's " + *chain0 + " and B's " + *chain + " of " + s.p +
                          " are positive since " + s.p + " is stable (Hurwitz's criterion)";
            if (stable_name_.empty()) stable_name_ = s.p;
          }
          return;
        }
    }
    if (!in_s)  // a gap that is positive over a stable hypothesis's root gaps
      for (const Stable* source : root_sources()) {
        const Stable& s = *source;
        std::string why;
        const std::optional<std::vector<Poly>> over = over_roots(s, {g}, why);
        if (!over || !positive(over->front())) continue;
        certified(any_sign, 0);
        ++roots_gaps_comparisons_;
        roots_gaps_certified(s, formula::print(where), "the gap R - L", over->front().size());
        return;
      }
    throw NoCertificate{seen.empty() ? "the gap of " + formula::print(where) + ", expanded, is no " +
                                           (any_sign ? "nonzero" : "positive") +
                                           " multiple of Hermite's form v(x)^T B v(x) of a stable hypothesis's polynomial in " +
                                           (in_s ? "s" : "one of the parameters")
                                     : "the gap of " + formula::print(where) + ": " + seen};
  }

  // A polynomial argument as written, parenthesised unless it is a name.
  static std::string printed(const Node& n) {
    const std::string p = formula::print(n);
    return std::all_of(p.begin(), p.end(), [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }) ? p : "(" + p + ")";
  }

  // A polynomial argument in s as coefficients in the parameters.
  std::vector<Poly> in_s(const Node& n) {
    std::vector<Poly> out;
    for (const Quot& q : expander_.polynomial(n)) {
      const std::optional<Poly> c = polynomial(q);
      if (!c) throw NoCertificate{"a coefficient of " + formula::print(n) + " has a denominator that is not constant"};
      out.push_back(*c);
    }
    return out;
  }

  // real_simple_roots(Q) and stable(Q) with Q a nonzero multiple of U or V (of U(-s) or
  // V(-s)), interlaced(Q, R) with {Q, R} multiples of {U, V} or of {U, s V}, for a stable
  // hypothesis whose B is positive definite.
  void predicate(const Node& call) {
    const std::string what = formula::print(call);
    const bool known = call.kind == K::call &&
                       ((call.builtin == B::real_simple_roots && call.args.size() == 1) ||
                        (call.builtin == B::stable && call.args.size() == 1) || (call.builtin == B::interlaced && call.args.size() == 2));
    if (!known) throw NoCertificate{"not a comparison or a root predicate of U and V: " + what};
    for (const Node& a : call.args)
      if (a.type != Type::polynomial) throw NoCertificate{"not a root predicate of polynomials: " + what};
    std::vector<std::vector<Poly>> args;
    for (const Node& a : call.args) args.push_back(in_s(a));
    std::string seen, over_roots_seen;
    for (Stable& s : stable_) {
      auto is = [](const std::vector<Poly>& f, const std::vector<Poly>& g) { return list_multiple(f, g).has_value(); };
      auto reflected = [](std::vector<Poly> f) {  // f(-s)
        for (std::size_t k = 1; k < f.size(); k += 2) f[k] = multivariate::plus({}, f[k], -1);
        return f;
      };
      bool ok = false, positive = false, interlaced = false, shifted = false;
      if (call.builtin == B::real_simple_roots) {
        ok = is(args[0], s.u) || is(args[0], s.v);
      } else if (call.builtin == B::stable) {
        ok = positive = is(args[0], reflected(s.u)) || is(args[0], reflected(s.v));
        if (!ok && segment(args[0], what, seen)) return;
      } else {
        const auto& f = args[0];
        const auto& g = args[1];
        interlaced = true;
        if ((is(f, s.u) && is(g, s.v)) || (is(f, s.v) && is(g, s.u))) ok = true;
        else if ((is(f, s.u) && is(g, s.xv)) || (is(f, s.xv) && is(g, s.u))) ok = positive = shifted = true;
      }
      if (!ok) continue;
      const std::optional<std::string>& chain = definite(s.hermite, s);
      if (!chain) {
        seen = what + " is of U and V of " + s.name + ", but the Bezout matrix's " + s.hermite.indefinite;
        continue;
      }
      ++out_.predicates;
      out_.order = std::max(out_.order, s.hermite.b.size());
      positive_roots_ = positive_roots_ || positive;
      interlaced_ = interlaced_ || interlaced;
      shifted_ = shifted_ || shifted;
      roots_ += (roots_.empty() ? "" : ", ") + what;
      if (roots_of_.empty()) {
        roots_of_ = s.p + " (" + s.p + "(j omega) = U(omega^2) + j omega V(omega^2)), whose Bezout matrix B of V and U has its " +
                    *chain + " of " + s.p + " positive, since " + s.p + " is stable (Hurwitz's criterion)";
        if (stable_name_.empty()) stable_name_ = s.p;
      }
      return;
    }
    if (call.builtin == B::stable && stable_over_roots(args[0], what, printed(call.args[0]), over_roots_seen)) return;
    throw NoCertificate{(seen.empty() ? what +
                                            " is no root predicate that the Hermite certificate shows: real_simple_roots or stable "
                                            "of a multiple of U or V (of U(-s) or V(-s)), or interlaced of {U, V} or {U, s V}, "
                                            "of a stable hypothesis"
                                      : seen) +
                        (over_roots_seen.empty() ? "" : "; nor is it stable by its terms: " + over_roots_seen)};
  }

  // Polynomials in the parameters over Hermite-Biehler's root gaps of the stable hypothesis
  // p (hermite::hermite_biehler_roots): each parameter they involve must be, up to a rational
  // factor q, a coefficient a_k = q x of p, and is replaced by that coefficient's expression in
  // the gaps over q; a(d-1), where it is such a parameter, is a variable of its own (positive,
  // as every coefficient of a stable polynomial is), after the d - 1 gaps. At every point of
  // the box where p is stable, some gaps g > 0 give p's coefficients, so each polynomial's
  // value there is its value over the roots at those gaps. Nullopt with `why`.
  std::optional<std::vector<Poly>> over_roots(const Stable& p, const std::vector<Poly>& polys, std::string& why) const {
    const std::size_t d = p.a.size() - 1, vars = parameters_.size();
    const bool free_next = !multivariate::is_constant(p.a[d - 1]);
    const std::size_t gaps = d - 1 + (free_next ? 1 : 0);
    std::vector<std::optional<std::pair<std::size_t, Q>>> coefficient(vars);  // per parameter: a_k = q x
    for (std::size_t k = 0; k < d; ++k) {
      if (p.a[k].size() != 1) continue;
      const auto& [m, q] = *p.a[k].begin();
      std::size_t x = vars, degree = 0;
      for (std::size_t i = 0; i < vars; ++i)
        if (m[i] != 0) x = i, degree += m[i];
      if (degree == 1 && !coefficient[x]) coefficient[x] = std::make_pair(k, q);
    }
    if (free_next && !(p.a[d - 1].size() == 1 && coefficient_is(coefficient, d - 1))) {
      why = "a(" + std::to_string(d - 1) + ") of " + p.p + " is neither a number nor a multiple of one parameter";
      return std::nullopt;
    }
    multivariate::Monomial last(gaps, 0);  // the variable a(d-1), where it is one
    if (free_next) last[d - 1] = 1;
    const Poly next = free_next ? Poly{{last, Q(1)}}
                                : multivariate::constant(gaps, p.a[d - 1].empty() ? Q(0) : p.a[d - 1].begin()->second);
    const std::vector<Poly> a = hermite::hermite_biehler_roots(d, multivariate::constant(gaps, p.a[d].begin()->second), next, gaps);
    std::vector<std::optional<Poly>> value(vars);  // each parameter's expression in the gaps
    for (std::size_t i = 0; i < vars; ++i)
      if (coefficient[i]) value[i] = multivariate::times(a[coefficient[i]->first], multivariate::constant(gaps, 1 / coefficient[i]->second));
    std::vector<Poly> out;
    for (const Poly& f : polys) {
      Poly g;
      for (const auto& [m, c] : f) {
        Poly term = multivariate::constant(gaps, c);
        for (std::size_t i = 0; i < vars; ++i) {
          if (m[i] == 0) continue;
          if (!value[i]) {
            why = "it involves " + parameters_[i].name + ", which is no coefficient of " + p.p;
            return std::nullopt;
          }
          for (unsigned e = 0; e < m[i]; ++e) term = multivariate::times(term, *value[i]);
        }
        g = multivariate::plus(g, term, 1);
      }
      out.push_back(std::move(g));
    }
    return out;
  }
  static bool coefficient_is(const std::vector<std::optional<std::pair<std::size_t, Q>>>& coefficient, std::size_t k) {
    return std::any_of(coefficient.begin(), coefficient.end(), [k](const auto& c) { return c && c->first == k; });
  }
  // Nonzero with every coefficient positive: positive wherever every variable is.
  static bool positive(const Poly& p) {
    return !p.empty() && std::all_of(p.begin(), p.end(), [](const auto& t) { return t.second > 0; });
  }
  void roots_gaps_certified(const Stable& p, const std::string& what, const std::string& shown, std::size_t terms) {
    roots_gaps_ += (roots_gaps_.empty() ? "" : ", ") + what;
    roots_gaps_terms_ = std::max(roots_gaps_terms_, terms);
    if (!roots_gaps_of_.empty()) return;
    const std::size_t d = p.a.size() - 1;
    const std::string lead = "a" + std::to_string(d), next = "a" + std::to_string(d - 1);
    roots_gaps_of_ = "of " + p.p + (p.region ? " at a stable point of its plane (" + p.name + ")" : std::string()) + ", of degree " +
                     std::to_string(d) + ": " + p.p + "(s) = E(s^2) + s O(s^2) with E(x) = " + (d % 2 == 0 ? lead : next) +
                     " prod (x + t_i) and O(x) = " + (d % 2 == 0 ? next : lead) + " prod (x + s_j), 0 < t_1 < s_1 < t_2 < ..., for every stable " +
                     p.p + " (the zeros of the real and the imaginary part of " + p.p +
                     "(j omega) alternate, the imaginary part's at omega = 0 first: Hermite-Biehler), the roots written as sums g_1, "
                     "g_1 + g_2, ... of " + std::to_string(d - 1) + " gaps g > 0" +
                     (multivariate::is_constant(p.a[d - 1]) ? std::string() : " and " + next + " > 0 a variable too") + "; " + shown;
    if (stable_name_.empty()) stable_name_ = p.region ? p.p + " at some point of its plane" : p.p;
  }

  // The hypotheses whose root gaps over_roots may take: stable(P), then not region_empty(P).
  std::vector<const Stable*> root_sources() const {
    std::vector<const Stable*> out;
    for (const Stable& s : stable_) out.push_back(&s);
    for (const Stable& s : regions_) out.push_back(&s);
    return out;
  }

  // stable(R) whose coefficients are polynomials in a stable hypothesis P's: over P's root
  // gaps, R's coefficients and its determinants Delta(d - 1), Delta(d - 3), ... (Lienard-
  // Chipart's criterion, d R's degree), expanded exactly, have only positive terms, so they
  // are positive for every stable P and R is stable.
  bool stable_over_roots(const std::vector<Poly>& r, const std::string& what, const std::string& name, std::string& seen) {
    for (const Stable* source : root_sources()) {
      const Stable& p = *source;
      std::string why;
      std::optional<std::vector<Poly>> c = over_roots(p, r, why);
      if (!c) {
        seen = what + " over the root gaps of " + p.name + ": " + why;
        continue;
      }
      while (!c->empty() && c->back().empty()) c->pop_back();
      const std::size_t d = c->size() < 2 ? 0 : c->size() - 1;
      if (d == 0) {
        seen = what + ": of degree 0 over the root gaps of " + p.name;
        continue;
      }
      std::size_t terms = 0, k = 0;
      for (; k <= d && positive((*c)[k]); ++k) terms = std::max(terms, (*c)[k].size());
      if (k <= d) {
        seen = what + " over the root gaps of " + p.name + ": its coefficient of s^" + std::to_string(k) + " has a term that is not positive";
        continue;
      }
      std::vector<Poly> delta;
      try {
        delta = hermite::hurwitz_determinants(*c, d - 1);
      } catch (const std::length_error& e) {
        seen = what + " over the root gaps of " + p.name + ": " + e.what();
        continue;
      }
      std::string determinants, failed;
      for (std::size_t j = d - 1; j >= 1 && j < d && failed.empty(); j -= 2) {
        if (!positive(delta[j - 1])) failed = "Delta(" + std::to_string(j) + ")";
        terms = std::max(terms, delta[j - 1].size());
        determinants += (determinants.empty() ? "" : ", ") + ("Delta(" + std::to_string(j) + ")");
      }
      if (!failed.empty()) {
        seen = what + " over the root gaps of " + p.name + ": its " + failed + " has a term that is not positive";
        continue;
      }
      ++out_.predicates;
      ++roots_gaps_predicates_;
      roots_gaps_certified(p, what, name + "'s coefficients" +
                                        (determinants.empty() ? std::string() : " and its determinants " + determinants +
                                                                                    " of Lienard-Chipart's criterion") +
                                        " (" + name + " of degree " + std::to_string(d) + ")", terms);
      return true;
    }
    return false;
  }

  // stable(R) with R a nonzero multiple of t P + (1 - t) Q, for stable hypotheses P and Q of
  // one degree and one constant leading coefficient, t a parameter in [0, 1] on the box that
  // neither involves, and R's Bezout matrix identically t B_P + (1 - t) B_Q (a difference
  // P - Q that moves a0 and a1 only): then B_R is positive definite, its chain of minors is
  // (identically, for the generic polynomial of that degree) Delta(d - 1), Delta(d - 3), ...
  // of R, and R's coefficients are convex combinations of positive ones, so R is stable
  // (Lienard-Chipart's criterion).
  bool segment(const std::vector<Poly>& r, const std::string& what, std::string& seen) {
    const std::size_t vars = parameters_.size();
    for (Stable& p : stable_)
      for (Stable& q : stable_) {
        if (&p == &q || p.a.size() != q.a.size() || p.a.back() != q.a.back()) continue;
        for (std::size_t i = 0; i < vars; ++i) {
          const Parameter& t = parameters_[i];
          if (!p.a_free_of[i] || !q.a_free_of[i] || t.lo < 0 || t.hi > 1 || t.lo == t.hi) continue;
          multivariate::Monomial m(vars, 0);
          m[i] = 1;
          const Poly tp{{m, Q(1)}}, rest = multivariate::plus(multivariate::constant(vars, 1), tp, -1);  // t, 1 - t
          auto mix = [&](const Poly& x, const Poly& y) { return multivariate::plus(multivariate::times(tp, x), multivariate::times(rest, y), 1); };
          std::vector<Poly> expected;
          for (std::size_t k = 0; k < p.a.size(); ++k) expected.push_back(mix(p.a[k], q.a[k]));
          if (!list_multiple(r, expected)) continue;
          const auto [u, v] = hermite::hermite_biehler_parts(expected);
          const Matrix b = hermite::bezout(v, u);
          bool affine = b.size() == p.hermite.b.size() && b.size() == q.hermite.b.size();
          for (std::size_t x = 0; affine && x < b.size(); ++x)
            for (std::size_t y = 0; affine && y < b.size(); ++y) affine = b[x][y] == mix(p.hermite.b[x][y], q.hermite.b[x][y]);
          if (!affine) {
            seen = what + " is of t " + p.p + " + (1 - t) " + q.p + ", but its Bezout matrix is not t B_P + (1 - t) B_Q";
            continue;
          }
          const std::optional<std::string>& cp = definite(p.hermite, p);
          const std::optional<std::string>& cq = definite(q.hermite, q);
          if (!cp || !cq) {
            seen = what + " is of t " + p.p + " + (1 - t) " + q.p + ", but a Bezout matrix's " + (cp ? q : p).hermite.indefinite;
            continue;
          }
          const std::size_t d = p.a.size() - 1;
          const Q lead = p.a.back().begin()->second;
          std::string why;
          const std::optional<std::string> generic = hermite::lienard_chipart_chain(d, lead, &why);
          if (!generic) {
            seen = what + ": " + why;
            continue;
          }
          ++out_.predicates;
          out_.order = std::max(out_.order, b.size());
          segments_ += (segments_.empty() ? "" : ", ") + what;
          if (segment_of_.empty()) {
            segment_of_ = "R = t " + p.p + " + (1 - t) " + q.p + " up to a constant factor, t the parameter " + t.name +
                          " in [0, 1] on the box, which neither involves: each coefficient of R is a convex combination of " +
                          p.p + "'s and " + q.p + "'s, positive since they are stable (Stodola's condition), and R's Bezout matrix "
                          "B_R of V and U is identically t B_P + (1 - t) B_Q, positive definite since B_P and B_Q are (their " + *cp +
                          " of " + p.p + " and " + *cq + " of " + q.p + " are positive since both are stable: Hurwitz's and Sylvester's "
                          "criteria), so B_R's principal minors are positive; and the Bezout matrix of every polynomial of degree " +
                          std::to_string(d) + " with leading coefficient " + to_string(lead) + " has its " + *generic +
                          " of that polynomial, identically (checked on the generic one): exactly the determinants of "
                          "Lienard-Chipart's criterion, so R, whose coefficients are positive, is stable";
            if (stable_name_.empty()) stable_name_ = p.p + " and " + q.p;
          }
          return true;
        }
      }
    return false;
  }

  std::string text() const {
    const std::size_t others = rates_ + coefficients_ + out_.predicates + roots_gaps_comparisons_;
    const std::string comparisons =
        out_.inequations == 0 ? " L < R (or L <= R)" : " L < R, L <= R or L != R (of polynomials in s: coefficient by coefficient)";
    const std::string form = comparisons + ", expanded exactly over Q, is identically c v(x)^T B v(x) for a rational c " +
                             (out_.inequations == 0 ? "> 0" : "(> 0 unless L != R, there nonzero)") + " and one parameter x" +
                             (out_.inequations == 0 ? "" : " (or s)") + " (" + first_ +
                             "), so B is positive definite (Sylvester's criterion)";
    if (others == 0)
      return "the gap R - L of " + (out_.gaps == 1 ? std::string("its comparison") : "each of its " + std::to_string(out_.gaps) + " comparisons") +
             form + " and the conclusion holds at every real value of that parameter for every stable " + stable_name_ +
             ", not only in the box, whatever the other hypotheses";
    auto count = [](std::size_t n, const std::string& what) {
      return (n == 1 ? std::string("the gap R - L of one comparison") : "the gap R - L of each of " + std::to_string(n) + " comparisons") + what;
    };
    std::vector<std::string> clauses;
    if (forms_ > 0)
      clauses.push_back(count(forms_, form + ", and the gap is positive (nonzero, for L != R) at every real value of that parameter"));
    if (coefficients_ > 0)
      clauses.push_back(count(coefficients_, " is identically c a_k for a rational c > 0 and a coefficient a_k of a stable hypothesis's "
                                             "polynomial, positive since the polynomial is stable with a positive leading "
                                             "coefficient (Stodola's condition)"));
    if (rates_ > 0)
      clauses.push_back(count(rates_, " is identically c (e(x)^T B0 e(x) + x e(x)^T B e(x)) (" + first_rate_ +
                                          "), so B0 and B are positive definite (Sylvester's criterion) and the gap is positive "
                                          "at every x >= 0"));
    if (!roots_.empty()) {
      std::string r = "the root predicates " + roots_ + " are of nonzero multiples of U and V (U(-s), V(-s)" +
                      std::string(shifted_ ? ", s V" : "") + ") of " + roots_of_ +
                      ": a nonreal root z of U or of V would make v(z)^H B v(z) = (V(conj z) U(z) - V(z) U(conj z)) / (conj z - z) "
                      "zero, and a multiple root r would make v(r)^T B v(r) = V'(r) U(r) - V(r) U'(r) zero, against B positive "
                      "definite (Sylvester's criterion), so every root of U and of V is real and simple (Hermite)";
      if (positive_roots_)
        r += "; U(-t) = a0 + a2 t + ... and V(-t) = a1 + a3 t + ... have only positive coefficients (Stodola's condition), so "
             "those roots are positive";
      if (interlaced_)
        r += std::string("; V(r) U'(r) < 0 at each root r of U and V'(t) U(t) > 0 at each root t of V (the same form on the "
                         "diagonal), so each changes sign between consecutive roots of the other") +
             (shifted_ ? ", and at the first root t1 of V, V'(t1) < 0 < V(0) = a1, so U(t1) < 0 < U(0) = a0" : "");
      clauses.push_back(r);
    }
    if (!segments_.empty()) clauses.push_back("the segment predicates " + segments_ + " are of " + segment_of_);
    if (!roots_gaps_.empty())
      clauses.push_back(roots_gaps_ + " over Hermite-Biehler's root parametrisation " + roots_gaps_of_ +
                        ", expanded exactly over Q, have only positive terms (at most " + std::to_string(roots_gaps_terms_) +
                        "), so they are positive at every value of those variables, that is, for every stable polynomial of that degree" +
                        (roots_gaps_predicates_ > 0 ? std::string(", and a polynomial of positive coefficients whose determinants "
                                                                  "Delta(d - 1), Delta(d - 3), ... are positive is stable "
                                                                  "(Lienard-Chipart's criterion)")
                                                    : ""));
    std::string out;
    for (const std::string& c : clauses) out += (out.empty() ? "" : "; ") + c;
    return out + "; so the conclusion holds for every stable " + stable_name_ +
           ", not only in the box (at every value of the parameters that those steps allow), whatever the other hypotheses";
  }
};

}  // namespace

std::optional<HermiteCertificate> hermite_certificate(const FileClaim::Part& part, std::string* why) {
  const Statement& s = part.statement;
  if (!s.scope || !s.instance || !s.conclusion) {
    if (why) *why = "the part is not stated in the claim language";
    return std::nullopt;
  }
  return expansion::attempt([&] { return Certifier(s, part.claim.parameters).certify(); }, why);
}

std::optional<SolverFreeCertificate> solver_free_certificate(const FileClaim::Part& part) {
  if (const std::optional<PositivityCertificate> c = positivity_certificate(part))
    return SolverFreeCertificate{kPositivityCertificate, "expansion", c->text, false};
  if (const std::optional<HermiteCertificate> h = hermite_certificate(part))
    return SolverFreeCertificate{kHermiteCertificate, "bezoutian", h->text, true};
  return std::nullopt;
}

}  // namespace stabgeom::proofs
