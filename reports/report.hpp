// Verification reports: what `stabgeom verify --out DIR` writes.
//
//   DIR/index.html      one self-contained page: the index table and a section per claim
//                       (statement, parameter space, certificate in exact rationals, the
//                       re-check and rerun commands, inline SVG plots)
//   DIR/report.json     the verdicts (schema in reports/SCHEMA.md)
//   DIR/claims/ID.md    a Markdown page per claim, with its plot as DIR/claims/ID.svg
//   DIR/junit.xml       JUnit XML: confirmed passes, refuted fails, inconclusive is skipped
//   DIR/run.json        the run record: times, build (version, git hash, libraries)
//   DIR/store.json      for prove and verify --prove: the proof store, every proved part's
//                       entry keyed by the digest of its solver input (proof_store.hpp)
//
// Everything but run.json, junit.xml and the HTML lines marked data-volatile (the times
// and the build) depends only on the claims, the seed, the budget and the method, byte for
// byte: the committed report is compared on exactly that. The directory is written beside
// DIR and swapped into place atomically, so a failure or a kill leaves the old report whole;
// DIR must be new, empty or a stabgeom report (output.hpp: the marker DIR/.stabgeom-report).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "proofs/claim.hpp"
#include "proofs/proof_store.hpp"
#include "proofs/prove.hpp"
#include "proofs/verify.hpp"

namespace stabgeom::reports {

struct ReportEntry {
  const proofs::Claim* claim = nullptr;
  proofs::Verdict verdict;
  double seconds = 0;  // volatile: wall time of the verdict
  // Further files of the claim, written as DIR/claims/<name> (the solver inputs of
  // `prove`: ID.smt2, with the command that reruns them in its first lines).
  std::vector<std::pair<std::string, std::string>> files;
  // Its proofs, for the proof store (DIR/store.json; proofs/proof_store.hpp).
  std::vector<proofs::StoredProof> proofs;
};

struct RunRecord {
  std::uint64_t seed = 1;
  long budget = 200;
  proofs::Method method = proofs::Method::search;
  bool prove = false;            // verify --prove
  bool no_prove = false;         // verify --no-prove
  long effort = 0;               // --prove-effort, where not the default
  double timeout = 20;           // prove, verify --prove
  proofs::Backend backend = proofs::Backend::all;  // prove
  int threads = 0;
  double seconds = 0;    // volatile: the whole run
  std::string started;   // volatile: UTC, ISO 8601
  int ranks = 1;         // MPI ranks that shared the work (1: one process)
  // Volatile: wall time of each work unit judged in this run (a claim, or one part of a
  // claim judged in parts), for sizing a cluster run (bench/cluster_bench.cpp).
  struct Unit {
    std::string claim, part;  // part: empty for a whole claim
    double seconds = 0;
  };
  std::vector<Unit> units;
  // Volatile: every unit of work as the run shared it out (cli/cluster.hpp): a piece of a
  // claim's baseline, a search run, a prover on a part, a verdict; `stage` orders the
  // units of one claim or part that wait for each other (0 first).
  struct Work {
    std::string claim, part, what;
    int stage = 0;
    double seconds = 0;
  };
  std::vector<Work> work;
};

// The command that reruns the verdict with the same seed, budget and method (for a prove
// run, its timeout and back-end).
std::string rerun_command(const proofs::Claim& c, const RunRecord& run);

// Writes the report; throws Error (cannot-write) naming `option` when DIR cannot be written.
void write_report(const std::string& dir, const std::vector<ReportEntry>& entries, const RunRecord& run,
                  const std::string& option);

}  // namespace stabgeom::reports
