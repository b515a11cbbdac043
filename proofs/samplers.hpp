// Where the points of a claim-language claim are drawn beside the uniform box: where its
// hypotheses' stability holds, and on the sets where its atoms change truth.
//
//  - Hypothesis sampling: for each polynomial P of a stable(P) hypothesis whose lower
//    coefficients are each one parameter (coeff(P, k) = alpha p + beta, p in no other
//    coefficient of P, found by probing exactly), a Hurwitz polynomial is drawn from its
//    roots (real ones and complex pairs, log-uniform moduli), scaled s -> lambda s into the
//    parameters' box, and its coefficients set; a second polynomial that shares parameters
//    with one drawn before takes its remaining coefficients from it, moved by a random
//    factor while a floating Routh test says it stays stable. Without such a hypothesis the
//    conclusion's stable(P) is used. Only Hurwitz stability is drawn so; the exact check
//    still decides every point.
//  - Boundaries: (1) every comparison l REL r of the hypotheses and the conclusion outside
//    sums, with each continuous parameter in which l - r is affine, solved exactly for
//    l = r; (2) every stability atom (stable, shifted_stable, sector_stable, schur_stable)
//    with a root put on the edge of its region: P(z) = 0 at a rational z on the edge
//    (i w, -sigma + i w, -x + i mu x, a rational point of the unit circle, or the real
//    edge point), solved exactly for one or two parameter coefficients.
// Points outside the box are dropped (nullopt). Everything is deterministic: a sampler
// takes its randomness from the word it is given, a boundary from the point's own values.
#pragma once

#include <memory>
#include <vector>

#include "proofs/claim.hpp"
#include "proofs/formula.hpp"
#include "proofs/formula_eval.hpp"

namespace stabgeom::proofs::formula {

// What the samplers look at: one instance of a claim's goal. `keep` holds what the
// references point into.
struct SamplingGoal {
  const Scope* scope = nullptr;
  const Plane* plane = nullptr;
  const Instance* instance = nullptr;
  std::vector<const Node*> hypotheses;
  const Node* conclusion = nullptr;
  std::vector<Parameter> parameters;  // the instance's, in point order
  std::shared_ptr<const void> keep;
};

// The hypothesis samplers (none where no stable(P) has parameter coefficients).
std::vector<Sampler> hypothesis_samplers(const SamplingGoal& g);
// The boundaries of the goal's atoms, at most kMaxBoundaries.
std::vector<Boundary> atom_boundaries(const SamplingGoal& g);
inline constexpr std::size_t kMaxBoundaries = 24;

}  // namespace stabgeom::proofs::formula
