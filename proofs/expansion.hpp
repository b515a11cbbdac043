// Exact expansion of claim-language terms at one instance: every scalar term becomes a
// quotient of polynomials over Q in the instance's parameters (proofs/multivariate.hpp), and
// every polynomial in s a list of such quotients, one per power of s. What the symmetry check
// (symmetry.hpp) compares at x and at sigma(x), and what the positivity certificate
// (positivity.hpp) reads the signs of.
//
// The expansion is structural: sums, products and quotients are multiplied out, constant
// denominators folded into the numerator and a common monomial factor cancelled, but there
// is no polynomial gcd. Products past 5000 terms, an expansion past a million products of
// terms (a bound on its time), and terms it does not know (root predicates, degree(), region
// functions ...) throw Unexpandable naming the term.
#pragma once

#include <cstddef>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "geom/rational.hpp"
#include "proofs/formula.hpp"
#include "proofs/formula_eval.hpp"
#include "proofs/multivariate.hpp"
#include "proofs/scaling.hpp"

namespace stabgeom::proofs::expansion {

using Poly = multivariate::Polynomial;
struct Quot {
  Poly num, den;
};
// A polynomial in s whose coefficients are quotients, ascending; no trailing zero.
using PolyS = std::vector<Quot>;

// What could not be expanded: the printed term and why.
struct Unexpandable {
  std::string term;
  std::string reason;
};

// The number v, and the variable x_i, as quotients in `vars` variables.
Quot number(const Q& v, std::size_t vars);
Quot variable(std::size_t i, std::size_t vars);

// The product, refused (Unexpandable at `where`) past 5000 terms.
Poly times(const Poly& a, const Poly& b, const formula::Node& where);
// The quotient with constant denominators folded into the numerator and the common
// monomial factor of numerator and denominator cancelled.
Quot tidy(Quot q);

class Expander {
 public:
  // `env`: each parameter's value (the instance's point order), a quotient in the variables.
  // `strict`: divisions by constants only. `who` names the caller in the reasons ("the
  // symmetry check").
  Expander(const formula::Scope& scope, const formula::Instance& instance, std::vector<Quot> env, bool strict,
           std::string who);

  Quot one() const;
  Quot number(const Q& v) const;
  // An index or exponent: an integer fixed per instance, of at most 256.
  long whole(const formula::Node& n);

  Quot add(const Quot& a, const Quot& b, int sign, const formula::Node& where);
  Quot mul(const Quot& a, const Quot& b, const formula::Node& where);
  Quot div(const Quot& a, const Quot& b, const formula::Node& where);

  Quot scalar(const formula::Node& n);
  PolyS polynomial(const formula::Node& n);

  // The values of the sum indices around the term being expanded (innermost last).
  std::vector<long>& bound() { return bound_; }

  [[noreturn]] void refuse(const formula::Node& where, const std::string& reason) const;

 private:
  const formula::Scope& scope_;
  const formula::Instance& instance_;
  std::vector<Quot> env_;
  bool strict_;
  std::string who_;
  std::size_t vars_;
  std::size_t work_ = 0;  // term products so far (bounded)
  std::vector<long> bound_;
  std::map<std::size_t, PolyS> polynomials_;

  Poly product(const Poly& a, const Poly& b, const formula::Node& where);  // counted against the bound
  Quot parameter(std::size_t index, const formula::Node& n);
  const PolyS& named(std::size_t slot);  // a named polynomial, expanded once
  Quot value_at(const PolyS& p, const Quot& t, const formula::Node& n);
  static PolyS trim(PolyS p);
  PolyS combine(const PolyS& a, const PolyS& b, int sign, const formula::Node& n);
  PolyS multiply(const PolyS& a, const PolyS& b, const formula::Node& n);
};

// Each parameter of the box a variable, or its value where its range is one point: the
// environment in which the certificates (positivity.hpp, hermite.hpp) expand a part's terms.
std::vector<Quot> box_environment(const std::vector<Parameter>& parameters);

// Why a certificate was not found: what is not a conjunction of comparisons of scalars,
// or what the certificate's own test refused.
struct NoCertificate {
  std::string why;
};

// make()'s certificate, or nullopt with `why` (where given): NoCertificate's reason, or the
// term that does not expand.
template <class Make>
auto attempt(Make&& make, std::string* why) -> std::optional<decltype(make())> {
  try {
    return make();
  } catch (const NoCertificate& e) {
    if (why) *why = e.why;
  } catch (const Unexpandable& e) {
    if (why) *why = "\"" + e.term + "\" does not expand: " + e.reason;
  }
  return std::nullopt;
}

// Each comparison of a conclusion made of conjunctions (and, all(...) of at most 256
// conjuncts, named subexpressions) of chains of <, <=, >, >= between scalar terms, as
// each(low, high, strict, chain): low < high, or low <= high where not strict; and where
// `inequation` is given, each L != R (of scalars or of polynomials) as inequation(L, R,
// chain); where `predicate` is given, each call of a predicate other than all(...)
// (stable(Q), real_simple_roots(Q) ...) as predicate(call). Throws NoCertificate at the
// first thing that is not one (an equation, another comparison of polynomials, a predicate
// where none is taken). `e` binds the indices of all(...).
using Comparison = std::function<void(const formula::Node& low, const formula::Node& high, bool strict, const formula::Node& chain)>;
using Inequation = std::function<void(const formula::Node& l, const formula::Node& r, const formula::Node& chain)>;
using Predicate = std::function<void(const formula::Node& call)>;
void for_each_comparison(const formula::Node& conclusion, const formula::Scope& scope, Expander& e, const Comparison& each,
                         const Inequation& inequation = {}, const Predicate& predicate = {});

}  // namespace stabgeom::proofs::expansion
