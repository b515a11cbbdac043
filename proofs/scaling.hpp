// Scale invariance: a claim that a change of the frequency scale, s -> lambda s (lambda > 0),
// does not change. A claim file declares it ([scaling]): each parameter p is multiplied by
// lambda^w(p) (its weight; unlisted parameters have weight 0), and one parameter of positive
// range is fixed to 1 in the normalised form that the decision procedures are given:
//
//   [scaling]                                   # or: scaling = { weights = ..., fix = ... }
//   weights = { "a[k]" = "n - k", x = 2 }       # a[k] -> lambda^(n-k) a[k], x -> lambda^2 x
//   fix = "a[n - 1]"
//
// For P = s^n + a[n-1] s^(n-1) + ... + a[0] these weights are those of lambda^n P(s/lambda),
// whose roots are lambda times P's: stability, real roots, sectors and root counts stay.
//
// The declaration is checked exactly at every instance, never trusted: every atom of the
// hypotheses and the conclusion must be invariant. The check is structural (a sufficient
// condition, after the claim language's operations): every scalar term is weighted
// homogeneous, of one degree d (its value times lambda^d), sums and comparisons join terms
// of equal degree (0 joins any), and a polynomial given to a root predicate has coefficients
// of degrees D - k u (k the power of s): its roots scale by lambda^u > 0 (Schur stability and
// a disc need u = 0; shifted_stable(P, sigma) needs sigma of degree u). Region and curve
// predicates are not checked, so a claim that uses them cannot declare a scaling. A failed
// check is an error of the file: the reason names the term and the two degrees.
//
// What the normalised form proves: fix = 1, every other weighted parameter over its whole
// orbit ((0, oo) for a positive range, [0, oo) for one from 0, and so on), the unweighted
// ones in their ranges. Every point of the box lies on the orbit of one of its points (lambda
// = fix^(-1/w)), and an invariant claim holds along an orbit or nowhere on it: a proof of the
// normalised form is one for every point of those orbits, the box among them.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "geom/rational.hpp"
#include "proofs/formula_eval.hpp"

namespace stabgeom::proofs {

struct Scaling {
  std::vector<Q> weights;  // per parameter of the instance, in the claim's order; 0: unscaled
  std::size_t fixed = 0;   // the parameter set to 1
  // "a[k] -> lambda^(n - k) a[k], x -> lambda^2 x; a[n - 1] = 1", as the file declares it
  std::string declared;
};

// Why `term` is not invariant under the weights, for the error the loader raises.
struct NotInvariant {
  std::string term;    // the printed term
  std::string reason;  // "a2*a3 has degree 3 and a1 degree 2"
};

// Checks that every hypothesis and the conclusion is invariant under the weights (by the
// point's index, as Instance places them); throws NotInvariant otherwise. Integer
// expressions (indices, exponents) are evaluated at the instance.
void check_invariance(const formula::Scope& scope, const formula::Instance& instance,
                      const std::vector<const formula::Node*>& hypotheses, const formula::Node& conclusion,
                      const std::vector<Q>& weights);

// The range a weighted parameter takes over the orbits of [lo, hi]: the bounds that stay
// (lo > 0: lo becomes an open 0, no upper bound; and so on). For the encoders.
struct OrbitRange {
  bool has_lo = false, lo_open = false, has_hi = false, hi_open = false;  // the bound is 0 where present
};
OrbitRange orbit_of(const Q& lo, const Q& hi);

// "every a[0] ... > 0, x >= 0 with a[4] = 1": the normalised form's domain in words, for
// the instance's parameters (the claim's, in its order).
std::string normalised_domain(const Scaling& s, const std::vector<Parameter>& parameters);

// The value of an integer expression fixed per instance (literals, degrees, and + - * /
// floor of them), with `bound` the values of the sum indices in scope (a weight's index);
// nullopt where it has none (a division by zero, a name that is not fixed).
std::optional<Q> fixed_value(const formula::Scope& scope, const formula::Instance& instance, const formula::Node& n,
                             std::vector<long> bound);

}  // namespace stabgeom::proofs
