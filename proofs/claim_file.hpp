// Claim files: users state their own claims in TOML, without recompiling.
//
// A file declares the parameters with exact ranges, a polynomial family (its coefficients
// as rational expressions in the parameters, parsed exactly by GiNaC), optionally the
// plane or section that region predicates look at, the hypotheses and the conclusion (each
// a list of terms), and the expected verdict. Example (examples/ has more):
//
//   id = "example.n3.wedge"
//   statement = "n = 3: P is stable where 0 < a0 < 2 a1"
//   expect = "confirmed"
//   [parameters]
//   a0 = ["-4", "16"]                 # [lo, hi], exact rationals (strings or integers)
//   a1 = { range = ["1/16", 16], linear = true }
//   [polynomial]
//   coefficients = ["a0", "a1", "2", "1"]   # a0 + a1 s + 2 s^2 + s^3, ascending
//   [plane]
//   axes = [0, 1]                     # the (a0, a1) plane of P, for region predicates
//   # or [section]: p0, p1, p2 coefficient lists; the plane is p0 + k1 p1 + k2 p2
//   [claim]
//   hypotheses = ["a0 > 0", "a0 < 2*a1"]
//   conclusion = "stable"              # a term, or a list of terms that must all hold
//
// Terms: a relation "LHS op RHS" (op one of < <= > >= == !=) between rational expressions
// in the parameters or the numeric predicates region_components, curve_self_intersections,
// curve_cusps and sup_k1, inf_k1, sup_k2, inf_k2 (the exact extremes of a bounded region's
// coordinates: algebraic numbers, compared through certified enclosures, undecided when an
// enclosure holds the other side); or a boolean predicate stable, region_empty,
// region_convex, region_bounded, optionally preceded by "not". Every term is decided exactly at rational
// points. Limits (enforced, with errors naming file:line:column): at most 32 parameters,
// degree 64, 32 terms, 2000 characters per expression, 300 digits per number, 1 MB per
// file.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "proofs/claim.hpp"

namespace stabgeom::proofs {

struct FileClaim {
  Claim claim;
  std::string path;
  std::optional<std::string> expect;  // "confirmed" or "refuted"
};

// Loads claim files, all or nothing: the first malformed file throws Error
// (bad-claim-file) naming "path:line:column", the reason and what was expected.
std::vector<FileClaim> load_claim_files(const std::vector<std::string>& paths);

// Loads one claim file from its text (`path` only names it in errors): for tests and
// the fuzz target.
FileClaim load_claim_text(const std::string& text, const std::string& path);

}  // namespace stabgeom::proofs
