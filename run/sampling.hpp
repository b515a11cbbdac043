// A sampled verdict in units: the exact baseline's points in pieces of
// proofs::kBaselinePiece (side by side on the ranks), then optionally each NLopt run of the
// search (waiting for the pieces: whether the baseline refuted the claim steers them), then
// the verdict, which joins them (baseline_verdict) and runs or merges the search. In a
// plain run the units run in index order, each claim's pieces just before its verdict: the
// work of verify_search, in the same order, with the same result.
#pragma once

#include <atomic>
#include <optional>
#include <vector>

#include "proofs/search.hpp"
#include "proofs/verdict_json.hpp"

namespace stabgeom::run::sampling {

using proofs::Json;

// How many pieces a claim's baseline of `budget` points takes.
long pieces(const proofs::Claim& c, long budget);

// Piece k of the claim's baseline: its points, evaluated; as it travels between ranks.
Json piece(const proofs::Claim& c, long k, const proofs::VerifyOptions& o);
// The pieces back from their results (errors rethrown).
std::vector<proofs::BaselinePiece> pieces_of(const proofs::Claim& c, const std::vector<Json>& results);

// Run r of the search, from the pieces' results: the run, or {"run": null} where the
// search makes none (or the baseline was interrupted). Numbers travel in hexadecimal
// floating point, exactly: the merge must see the bits the run saw.
Json search_run(const proofs::Claim& c, const proofs::SearchOptions& so, const std::vector<Json>& piece_results, int r);
// The runs back from their results: all of them, or nullopt where the search made none.
std::optional<std::vector<proofs::SearchRunResult>> runs_of(const std::vector<Json>& results);

// The verdict from the pieces' and (when split) the runs' results; with `search` off, the
// baseline alone (--method random).
proofs::Verdict verdict(const proofs::Claim& c, const proofs::SearchOptions& so, bool search,
                        const std::vector<Json>& piece_results, const std::vector<Json>& run_results);

}  // namespace stabgeom::run::sampling
