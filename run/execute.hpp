// One entry point for every run: verify, check FILE... and prove build a Job and hand it
// to execute(), which cuts it into work units (run/plan.hpp: a claim or a part; each
// sampled in pieces, run/sampling.hpp, or asked of the provers, run/prove_units.hpp),
// shares them out (run/cluster.hpp: in order in one process, over the ranks under
// mpirun), records finished claims in the checkpoint, and merges the verdicts in the
// items' order. The result is the same for any number of ranks.
#pragma once

#include <atomic>
#include <map>
#include <vector>

#include "reports/report.hpp"
#include "run/checkpoint.hpp"
#include "run/options.hpp"
#include "run/plan.hpp"

namespace stabgeom::run {

enum class Kind {
  verify,       // sampling and search (the provers too, with RunOptions::prove)
  check_files,  // the same for claim files, no checkpoint, no interrupt
  prove,        // the provers on every part in the claim language; C++ claims sampled
};

struct Job {
  Kind kind = Kind::verify;
  std::vector<Item> items;
  RunOptions options;
};

struct Result {
  bool coordinator = true;  // false on ranks other than 0, which hold nothing
  std::vector<Rebuilt> verdicts;  // by item
  std::vector<std::vector<std::pair<std::string, std::string>>> files;  // by item: solver inputs (prove)
  std::vector<std::vector<proofs::StoredProof>> stored;                 // by item: proof-store entries (prove)
  reports::RunRecord record;  // for --out
};

// Runs the job. With `checkpoint`, rank 0 first resumes what it holds (bad input there is
// agreed by every rank, as cluster::agree_setup does) and records every claim as it
// finishes. `interrupt` (set by SIGINT / SIGTERM) stops cleanly: a claim cut short is
// inconclusive (interrupted) and not recorded. Collective under MPI.
Result execute(const Job& job, Checkpoint* checkpoint, std::atomic<bool>* interrupt);

}  // namespace stabgeom::run
