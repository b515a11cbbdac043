// A symmetry of a claim: a map sigma of the parameters under which the hypotheses keep their
// truth and the conclusion's conjuncts are permuted. A claim file declares it ([symmetry]):
//
//   [symmetry]                                            # P -> s^n P(1/s) / P(0)
//   map = { "a[k]" = "coeff(P, n - k) / coeff(P, 0)" }    # unlisted parameters stay
//
// The claim is then judged conjunct by conjunct (one part per conjunct of the conclusion,
// an all(...) or an and), and a conjunct j that the provers leave open is proved where a
// conjunct k is proved with conjunct_j(x) equivalent to conjunct_k(sigma(x)) on the proof's
// domain D: for x in D with the hypotheses, sigma(x) is in D and satisfies them, so
// conjunct k holds at sigma(x), and so conjunct j at x.
//
// The declaration is checked exactly at every instance, never trusted. Every term is
// expanded into a quotient of polynomials over Q in the instance's parameters, once at x and
// once at sigma(x) (sigma's images substituted), and these identities are required:
//  - D is kept: each image is the parameter itself, or another parameter of the same range,
//    or (where D leaves the parameter only positive: a scaled parameter's orbit, or lo > 0)
//    a quotient of polynomials with positive coefficients in parameters positive on D;
//  - every hypothesis is kept: a comparison L rel R has (R - L)(sigma x) = m(x) (R - L)(x),
//    and stable(Q) has the coefficients of Q(sigma x) equal to m(x) times those of Q(x)
//    (the same roots) or of Q(x) reversed (the reciprocal roots, which are stable together
//    with Q's; Q's top coefficient nonzero on D), with m a monomial c x^e (e in Z^n) that
//    is positive on D (c > 0, every variable of odd power positive on D, every one of
//    nonzero power nonzero there);
//  - each conjunct j, a comparison, has a conjunct k of the same relation with
//    (R_k - L_k)(sigma x) = m(x) (R_j - L_j)(x), m such a monomial.
// The hypotheses and conjuncts may divide by constants only, so that their terms are
// defined wherever sigma(x) is. A failed identity is an error of the file naming the term.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "geom/rational.hpp"
#include "proofs/claim.hpp"
#include "proofs/formula_eval.hpp"
#include "proofs/scaling.hpp"

namespace stabgeom::proofs {

// The checked symmetry at one instance.
struct Symmetry {
  std::string declared;  // "a[k] -> coeff(P, n - k)/coeff(P, 0)"
  // Per conjunct j: the conjunct k whose truth at sigma(x) is conjunct j's at x, and the
  // factor m that links them ("1/a[0]^2").
  std::vector<std::size_t> image;
  std::vector<std::string> factor;
};

struct NotSymmetric {
  std::string term;    // the printed term
  std::string reason;  // why the identity fails
};

// One parameter's image under sigma: the tree (resolved with `index` as its only bound
// name, slot 0) and the index value; no tree: the parameter itself.
struct Image {
  const formula::Node* tree = nullptr;
  long index = 0;
};

// One conjunct: its comparison and the values of the sum indices around it (the all's k).
struct Conjunct {
  const formula::Node* tree = nullptr;
  std::vector<long> bound;
};

// Checks the symmetry at an instance: `images` per parameter (the claim's order),
// `scaling` the declared scaling (its orbits are D; null: D is the box). Throws
// NotSymmetric where an identity fails.
Symmetry check_symmetry(const formula::Scope& scope, const formula::Instance& instance,
                        const std::vector<Parameter>& parameters, const Scaling* scaling,
                        const std::vector<Image>& images, const std::vector<const formula::Node*>& hypotheses,
                        const std::vector<Conjunct>& conjuncts);

// The conjunct whose proof proves conjunct j: the first of j's images (image[j],
// image[image[j]], ...) that `proved` marks, before the chain returns to j; nullopt for none.
std::optional<std::size_t> proof_source(const Symmetry& s, std::size_t j, const std::vector<bool>& proved);

}  // namespace stabgeom::proofs
