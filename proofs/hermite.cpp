#include "proofs/hermite.hpp"

#include <algorithm>
#include <bit>
#include <cctype>
#include <stdexcept>

#include "proofs/expansion.hpp"

namespace stabgeom::proofs {
namespace hermite {
namespace {

constexpr std::size_t kMaxOrder = 16;
constexpr std::size_t kMaxTerms = 20000;
constexpr std::size_t kMaxWork = 50'000'000;  // products of terms in one matrix's minors: a bound on the time

}  // namespace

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

std::vector<Poly> hurwitz_determinants(const std::vector<Poly>& a) {
  const std::size_t d = a.empty() ? 0 : a.size() - 1;
  // H[i][k] = a(d - 2k + i - 1) (0-based i, k; zero outside 0 ... d): the rows
  // a(d-1) a(d-3) ..., ad a(d-2) ..., 0 a(d-1) ..., ...
  Matrix h(d, std::vector<Poly>(d));
  for (std::size_t i = 0; i < d; ++i)
    for (std::size_t k = 0; k < d; ++k) {
      const long index = static_cast<long>(d) - 2 * static_cast<long>(k) + static_cast<long>(i) - 1;
      if (index >= 0 && index <= static_cast<long>(d)) h[i][k] = a[static_cast<std::size_t>(index)];
    }
  return leading_minors(h);
}

std::optional<std::string> definite_by_hurwitz(const Matrix& b, const std::vector<Poly>& hurwitz, std::string* why) {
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
    std::size_t k = 0;
    for (; k < m; ++k) {
      std::optional<std::string> term;
      for (std::size_t j = 0; j < hurwitz.size() && !term; ++j)
        if (const std::optional<Q> c = multiple_of(minors[k], hurwitz[j]); c && *c > 0)
          term = (*c == 1 ? "" : to_string(*c) + " ") + "Delta(" + std::to_string(j + 1) + ")";
      if (!term) break;
      words += (words.empty() ? "" : ", ") + *term;
    }
    if (k == m) return std::string(trailing ? "trailing" : "leading") + " principal minors " + words;
    if (first.empty())
      first = "its " + std::string(trailing ? "trailing" : "leading") + " principal minor of order " + std::to_string(k + 1) +
              " is no positive multiple of a Hurwitz determinant";
  }
  return refuse(first);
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

// A polynomial that a hypothesis says is stable, and what its certificate needs.
struct Stable {
  std::string name;          // the hypothesis as written: "stable(P)"
  std::string p;             // its polynomial as written: "P", or "(P + s)"
  std::vector<Poly> a;       // its coefficients a0 ... ad in the parameters
  Matrix b;                  // the Bezout matrix of V and U
  std::vector<bool> free_of; // per parameter: whether no entry of b involves it
  std::optional<std::optional<std::string>> definite;  // computed once
  std::string indefinite;    // why not, where it is not
};

class Certifier {
 public:
  Certifier(const Statement& s, const std::vector<Parameter>& parameters)
      : statement_(s), parameters_(parameters), expander_(*s.scope, *s.instance, expansion::box_environment(parameters), false, "the Hermite certificate") {}

  HermiteCertificate certify() {
    for (const Node* h : statement_.hypotheses) hypothesis(*h);
    if (stable_.empty()) throw NoCertificate{"no hypothesis says stable(P) of a polynomial P of degree 2 or more with a positive constant leading coefficient"};
    expansion::for_each_comparison(*statement_.conclusion, *statement_.scope, expander_,
                                   [this](const Node& low, const Node& high, bool, const Node& chain) { gap(low, high, chain); },
                                   [this](const Node& l, const Node& r, const Node& chain) { inequation(l, r, chain); });
    if (out_.gaps == 0) throw NoCertificate{"the conclusion has no comparison to certify"};
    const std::string comparisons = out_.inequations == 0 ? " L < R (or L <= R)" : " L < R, L <= R or L != R (of polynomials in s: coefficient by coefficient)";
    out_.text = "the gap R - L of " + (out_.gaps == 1 ? std::string("its comparison") : "each of its " + std::to_string(out_.gaps) + " comparisons") +
                comparisons + ", expanded exactly over Q, is identically c v(x)^T B v(x) for a rational c " +
                (out_.inequations == 0 ? "> 0" : "(> 0 unless L != R, there nonzero)") + " and one parameter x" +
                (out_.inequations == 0 ? "" : " (or s)") + " (" + first_ +
                "), so B is positive definite (Sylvester's criterion) and the conclusion holds at every real value of that "
                "parameter for every stable " + stable_name_ + ", not only in the box, whatever the other hypotheses";
    return out_;
  }

 private:
  const Statement& statement_;
  const std::vector<Parameter>& parameters_;
  Expander expander_;
  std::vector<Stable> stable_;
  HermiteCertificate out_;
  std::string first_;        // the first comparison's certificate in words
  std::string stable_name_;  // and its stable polynomial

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
    }
  }

  void add_stable(const Node& n, const expansion::PolyS& p) {
    Stable s;
    s.name = formula::print(n);
    s.p = formula::print(n.args[0]);
    if (!std::all_of(s.p.begin(), s.p.end(), [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }))
      s.p = "(" + s.p + ")";
    for (const Quot& q : p) {
      const std::optional<Poly> c = polynomial(q);
      if (!c) return;
      s.a.push_back(*c);
    }
    if (s.a.size() < 3 || !multivariate::is_constant(s.a.back()) || s.a.back().empty() || s.a.back().begin()->second <= 0) return;
    std::vector<Poly> u, v;  // U(x) = a0 - a2 x + ..., V(x) = a1 - a3 x + ...
    for (std::size_t k = 0; k < s.a.size(); ++k) {
      const Poly term = (k / 2) % 2 == 0 ? s.a[k] : multivariate::plus({}, s.a[k], -1);
      (k % 2 == 0 ? u : v).push_back(term);
    }
    s.b = hermite::bezout(v, u);
    s.free_of.assign(parameters_.size(), true);
    for (const auto& row : s.b)
      for (const Poly& e : row)
        for (const auto& [m, c] : e)
          for (std::size_t i = 0; i < m.size(); ++i)
            if (m[i] != 0) s.free_of[i] = false;
    stable_.push_back(std::move(s));
  }

  // v(x)^T b v(x) with x the variable i, in b's variables and `extra` more (s, for a
  // comparison of polynomials in s).
  static Poly form(const Matrix& b, std::size_t i, std::size_t extra) {
    Poly out;
    for (std::size_t r = 0; r < b.size(); ++r)
      for (std::size_t k = 0; k < b.size(); ++k)
        for (const auto& [m, c] : b[r][k]) {
          multivariate::Monomial shifted = m;
          shifted.resize(m.size() + extra, 0);
          shifted[i] += static_cast<unsigned>(r + k);
          Q& x = out[shifted];
          x += c;
          if (x == 0) out.erase(shifted);
        }
    return out;
  }

  // Whether s's B is positive definite where P is stable, with the chain in words.
  const std::optional<std::string>& definite(Stable& s) {
    if (!s.definite) {
      try {
        s.definite = hermite::definite_by_hurwitz(s.b, hermite::hurwitz_determinants(s.a), &s.indefinite);
      } catch (const std::length_error& e) {
        s.definite = std::optional<std::string>{};
        s.indefinite = e.what();
      }
    }
    return *s.definite;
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

  // Whether g (in the parameters, and s last where in_s) is c v(x)^T B v(x) for a stable
  // hypothesis's B, x a parameter (or s) that B does not involve, c > 0 (c != 0 where
  // any_sign), and B positive definite.
  void match(const Poly& g, const Node& where, bool any_sign, bool in_s) {
    if (g.empty()) throw NoCertificate{"the gap of " + formula::print(where) + " is identically zero"};
    std::string seen;
    for (Stable& s : stable_)
      for (std::size_t i = in_s ? parameters_.size() : 0; i < parameters_.size() + (in_s ? 1 : 0); ++i) {
        if (!in_s && (!s.free_of[i] || parameters_[i].lo == parameters_[i].hi)) continue;
        const std::optional<Q> multiple = hermite::multiple_of(g, form(s.b, i, in_s ? 1 : 0));
        if (!multiple || (*multiple < 0 && !any_sign)) continue;
        const Q c = *multiple;
        const std::string x = in_s ? std::string("s") : parameters_[i].name;
        const std::optional<std::string>& chain = definite(s);
        if (!chain) {
          seen = "its gap is Hermite's form of " + s.name + " in " + x + ", but the Bezout matrix's " + s.indefinite;
          continue;
        }
        ++out_.gaps;
        out_.inequations += any_sign ? 1 : 0;
        out_.order = std::max(out_.order, s.b.size());
        if (first_.empty()) {
          const std::string m = std::to_string(s.b.size());
          const std::string v = s.b.size() == 1   ? "(1)"
                                : s.b.size() == 2 ? "(1, " + x + ")"
                                                  : "(1, " + x + ", ..., " + x + "^" + std::to_string(s.b.size() - 1) + ")";
          first_ = "c = " + to_string(c) + ", x the " + (in_s ? std::string("variable s") : "parameter " + x) + ", v(x) = " + v +
                   " and B the " + m + " x " + m +
                   " Bezout matrix of V and U, where " + s.p + "(j omega) = U(omega^2) + j omega V(omega^2) for the hypothesis " +
                   s.name + "; B's " + *chain + " of " + s.p + " are positive since " + s.p + " is stable (Hurwitz's criterion)";
          stable_name_ = s.p;
        }
        return;
      }
    throw NoCertificate{seen.empty() ? "the gap of " + formula::print(where) + ", expanded, is no " +
                                           (any_sign ? "nonzero" : "positive") +
                                           " multiple of Hermite's form v(x)^T B v(x) of a stable hypothesis's polynomial in " +
                                           (in_s ? "s" : "one of the parameters")
                                     : "the gap of " + formula::print(where) + ": " + seen};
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
