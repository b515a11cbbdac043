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

// One member of a part's portfolio: a back-end with an encoding.
struct Prover {
  Backend backend = Backend::z3;  // z3 or qepcad
  solve::Encoding encoding = solve::Encoding::lienard_chipart;
};

// The portfolio of every part under `o`, in the order its answers are combined: Z3 on the
// Lienard-Chipart and on the Routh encoding, QEPCAD B on the Lienard-Chipart one (those
// that o.backend allows). Each runs to its own answer, independently of the others, so
// that they can run side by side (on the ranks of an MPI job: cli/cluster.hpp), except
// that QEPCAD B waits for Z3 (see asked()).
std::vector<Prover> portfolio(const ProveOptions& o);

// What one prover said of a part, and who it is ("z3 4.8.12", "qepcad B 1.74").
struct Answered {
  std::string backend;
  solve::Attempt attempt;
};
Answered ask(const FileClaim::Part& part, const Prover& p, double timeout);

// The members of the portfolio whose answers prover k waits for: for QEPCAD B, the Z3
// ones before it (QEPCAD B is not asked once Z3 has a certified counterexample: it would
// only say that one exists, while the refutation is re-checked as a ground formula).
std::vector<std::size_t> waits_for(const std::vector<Prover>& portfolio, std::size_t k);
// Whether prover `p` is asked, given the answers it waits for (in waits_for's order).
bool asked(const Prover& p, const std::vector<Answered>& waited);

// The part's verdict from the answers of the provers asked (in portfolio order): a proof
// (confirmed, strength proved) re-checked by the other answers, a certified refutation
// re-checked as a ground formula, or, where no answer decides, the sampling verdict with
// every prover's reason. The solver inputs go to `inputs`, in the answers' order. Throws
// InternalError when one answer proves what another refutes (both inputs saved).
Verdict conclude(const FileClaim::Part& part, const ProveOptions& o, const std::vector<Answered>& answers,
                 std::vector<SolverInput>* inputs = nullptr);

// Decides one part: ask() each prover of the portfolio in turn (where asked()), then
// conclude() from the answers given. A proof
// (confirmed, strength proved), a certified refutation, or the
// sampling verdict with the procedures' reasons. Throws InternalError-like Error
// ("prover-disagreement") when one encoding proves what the other refutes with a model
// that the exact evaluator confirms; both inputs are then in `inputs`.
Verdict prove_part(const FileClaim::Part& part, const ProveOptions& o, std::vector<SolverInput>* inputs = nullptr);

// Every part of a claim stated in the claim language, combined as judge_file_claim does.
Verdict prove_file_claim(const FileClaim& f, const ProveOptions& o, const Claim*& worst,
                         std::vector<SolverInput>* inputs = nullptr);

}  // namespace stabgeom::proofs
