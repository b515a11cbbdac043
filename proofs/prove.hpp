// stabgeom prove: claims decided by the decision procedures (solve.hpp), each proof
// re-checked by the other encoding, each refutation certified by the exact evaluator and
// re-checked by the other encoding as a ground formula. Where the procedures give up (or
// cannot encode the claim) the sampling verdict stands, and the verdict says who gave up
// and after how long.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "proofs/claim_file.hpp"
#include "proofs/solve.hpp"

namespace stabgeom::proofs {

enum class Backend { z3, qepcad, all };

struct ProveOptions {
  double timeout = 20;   // seconds per encoding and part
  Backend backend = Backend::all;
  std::uint64_t seed = 1;
  long budget = 200;     // the sampling verdict's, where the procedures give up
  int threads = 0;
};

// The solver inputs of a part, for a reader to rerun without stabgeom.
struct SolverInput {
  std::string label, encoding;
  std::string format;  // "smt2" (z3) or "qepcad" (QEPCAD B)
  std::string text;
  long qepcad_cells = 0;  // for QEPCAD B: the memory it was run with (+N)
};

// Decides one part: a proof (confirmed, strength proved), a certified refutation, or the
// sampling verdict with the procedures' reasons. Throws InternalError-like Error
// ("prover-disagreement") when one encoding proves what the other refutes with a model
// that the exact evaluator confirms; both inputs are then in `inputs`.
Verdict prove_part(const FileClaim::Part& part, const ProveOptions& o, std::vector<SolverInput>* inputs = nullptr);

// Every part of a claim stated in the claim language, combined as judge_file_claim does.
Verdict prove_file_claim(const FileClaim& f, const ProveOptions& o, const Claim*& worst,
                         std::vector<SolverInput>* inputs = nullptr);

}  // namespace stabgeom::proofs
