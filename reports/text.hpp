// The terminal text of verdicts and evaluations: what verify, prove and check print
// without --json. A report format like the others (a checkpoint stores it, and a resumed
// run must print it byte for byte).
#pragma once

#include <string>

#include "proofs/claim.hpp"
#include "proofs/verify.hpp"

namespace stabgeom::reports {

// One line per part of a claim judged in parts (a degree family, an iff's directions):
// "  n = 5, =>: confirmed (proved) — re-check: ...".
std::string parts_text(const proofs::Verdict& v);

// A verdict as verify and prove print it: the verdict, the reason, the re-check command,
// where a refuted claim fails and its corrected form, the degrees in runs, and the parts.
std::string verdict_text(const proofs::Claim& c, const proofs::Verdict& v);

// A claim file's verdict as check FILE prints it, with `status` ("as expected", ...).
std::string file_verdict_text(const std::string& path, const proofs::Claim& c, const proofs::Verdict& v,
                              const std::string& status);

// An evaluation at one point as check --params prints it.
std::string evaluation_text(const proofs::Claim& c, const proofs::Point& p, const proofs::Evaluation& e);

}  // namespace stabgeom::reports
