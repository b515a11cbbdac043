// The JSON of claims, evaluations and verdicts: the fields that `list`, `check` and
// `verify --json` print and that reports write (reports/SCHEMA.md).
#pragma once

#include <nlohmann/json.hpp>

#include "proofs/claim.hpp"
#include "proofs/verify.hpp"

namespace stabgeom::reports {

nlohmann::ordered_json claim_json(const proofs::Claim& c);
nlohmann::ordered_json evaluation_json(const proofs::Claim& c, const proofs::Point& p, const proofs::Evaluation& e);
nlohmann::ordered_json verdict_json(const proofs::Claim& c, const proofs::Verdict& v);

}  // namespace stabgeom::reports
