// A proved part in units: each step of the prover strategy (proofs::steps: one back-end
// with one encoding) is a unit of its own, side by side on the ranks, waiting only for the
// steps that decide whether it is asked; then the part's verdict, from their answers
// (proofs::conclude). The single process interprets the same steps through
// proofs::prove_part, so the portfolio is described once.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "proofs/proof_store.hpp"
#include "proofs/prove.hpp"
#include "proofs/verdict_json.hpp"

namespace stabgeom::run::prove_units {

using proofs::Json;

// Step k's answer on the part, given the results of the steps it waits for (in
// step.unless_sat_of's order): the answer, or {"asked": false}.
Json answer(const proofs::FileClaim::Part& part, const std::vector<proofs::Step>& steps, std::size_t k,
            const std::vector<Json>& waited);

// The part's verdict from its steps' results (in step order), and, with `files`, the
// solver inputs as report files (name, content): ID[.part].ENCODING.smt2 with the plain
// z3 command in its first lines, ID[.part].lienard-chipart.qepcad with a .qepcad.sh
// beside it; then, for a proof, its proof-store entry (`stored`, keyed by the digest of
// the input that decided it). A disagreement of the back-ends is an InternalError naming
// the directory where both inputs were saved.
// `sampled`: the part's sampling verdict, which cross-checks a proof and stands where no
// answer decides.
proofs::Verdict verdict(const proofs::FileClaim::Part& part, const proofs::ProveOptions& po, const std::vector<Json>& answers,
                        std::vector<std::pair<std::string, std::string>>* files, std::vector<proofs::StoredProof>* stored,
                        const proofs::Verdict* sampled);

// The file stem of a part's solver inputs in a report's claims/ (what "z3 FILE" names):
// "ID" or "ID.LABEL" with the label made a file-name piece, distinct per part:
// ("nik23.stodola", "n = 5, =>") -> "nik23.stodola.n5.forward".
std::string solver_input_stem(std::string_view id, std::string_view label);

}  // namespace stabgeom::run::prove_units
