// The JSON of claims, evaluations, verdicts and prover answers: one codec, both
// directions side by side (after nlohmann/json's to_json/from_json), tested as a round
// trip over the catalogue (tests/proofs/verdict_json_test.cpp). It is what `list`,
// `check` and `verify --json` print, what reports write (reports/SCHEMA.md), what a
// checkpoint stores and what an MPI rank sends back.
#pragma once

#include <nlohmann/json.hpp>

#include <stdexcept>
#include <string>

#include "proofs/claim.hpp"
#include "proofs/claim_file.hpp"
#include "proofs/prove.hpp"
#include "proofs/verify.hpp"

namespace stabgeom::proofs {

using Json = nlohmann::ordered_json;

Json claim_json(const Claim& c);
Json evaluation_json(const Claim& c, const Point& p, const Evaluation& e);
// A verdict of claim `c` (for a claim judged in parts, the claim of its worst part: the
// one its certificate and representative belong to).
Json to_json(const Claim& c, const Verdict& v);

// A stored field that names nothing this build knows (a verdict, a strength, a method, a
// part's label, a prover's answer).
struct MalformedJson : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// to_json's inverse: the verdict rebuilt from its JSON, every stored point (certificate,
// first found, worst case) re-evaluated exactly at `c`; the parts' family values are read
// off `file` (null for a claim not judged in parts). Throws MalformedJson for a name this
// build does not know, nlohmann's exceptions for a missing or mistyped field, Error for a
// point outside the claim's space.
Verdict verdict_from_json(const Claim& c, const Json& j, const FileClaim* file);

// A point as it travels between ranks: its exact values, in parameter order.
Json point_json(const Point& p);
// Its inverse; an InternalError when the number of values is not the claim's.
Point point_from_json(const Json& j, const Claim& c, const std::string& what);

// A prover's answer as it travels between ranks, and back (the model's values exactly).
Json to_json(const Answered& a);
Answered answered_from_json(const Json& j, const Claim& c);

}  // namespace stabgeom::proofs
