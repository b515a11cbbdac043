// A positivity certificate: a proof of a part's conclusion that needs no solver to trust.
//
// Where the conclusion is a conjunction (and, all(...)) of comparisons L < R, L <= R, L > R,
// L >= R of scalar terms, each gap (R - L, or L - R) is expanded exactly over Q in the part's
// parameters (expansion.hpp) into N / D. A polynomial each of whose terms c x^e has c > 0 and
// every variable of odd power nonnegative on the box (its range's lower end >= 0) is >= 0 at
// every point of the box; if one of its terms has c > 0 and only variables positive on the
// box (lower end > 0), it is > 0 there. The signs of N and D give the gap's. The certificate
// holds at every point of the box whatever the hypotheses say, so it proves the part: the
// expansion and the signs of its coefficients are the whole argument. (Bernstein coefficients
// on the box were tried as a second test and removed: they decided no part of the catalogue.)
//
// Kuznetsov-Nikolaev's inequalities over the factor parameters (s + r)(s^2 + b s + c)... are
// such polynomials at every n; over the coefficients, under stable(P), they are not.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "proofs/claim.hpp"
#include "proofs/claim_file.hpp"

namespace stabgeom::proofs {

// The back-end name that verdicts proved by a certificate carry, and their encoding "expansion".
inline constexpr const char* kPositivityCertificate = "positivity certificate";

struct PositivityCertificate {
  std::size_t gaps = 0;   // comparisons certified
  std::size_t terms = 0;  // the most terms of one gap's numerator
  // "R - L of each of its 8 comparisons L < R (or L <= R), expanded exactly over Q in the
  // parameters, is a quotient N/D of polynomials (at most 690 terms) none of whose terms is
  // negative on the box (...), with a term positive there in D and, for a strict comparison,
  // in N, so the conclusion holds at every point of the box, whatever the hypotheses"
  std::string text;
};

// The certificate of the part's conclusion, or nullopt with `why` (where given) saying what
// failed first: a term that does not expand, a coefficient of the wrong sign, a variable
// that may be negative.
std::optional<PositivityCertificate> positivity_certificate(const FileClaim::Part& part, std::string* why = nullptr);

}  // namespace stabgeom::proofs
