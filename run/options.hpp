// What a run is asked to do, independently of the command that asked: the options of
// verify, check FILE... and prove that reach the engine (run/execute.hpp), the checkpoint
// (run/checkpoint.hpp) and the run record.
#pragma once

#include <cstdint>
#include <string>

#include <memory>

#include "proofs/method.hpp"
#include "proofs/proof_store.hpp"
#include "proofs/prove.hpp"

namespace stabgeom::run {

// Budgets beyond this are refused: each point costs up to tens of milliseconds.
inline constexpr long kMaxBudget = 1000000;

struct RunOptions {
  std::uint64_t seed = 1;
  long budget = 200;                                // exact points per claim (20x as many margin evaluations)
  proofs::Method method = proofs::Method::search;   // random, search, or prove (the command prove)
  int threads = 0;                                  // search threads; 0: all cores (one per rank under MPI)
  double seconds = 0;                               // wall-clock limit per claim for the search (0: none)
  bool progress = false;                            // a live line on stderr
  // Which parts in the claim language go to the decision procedures (verify, check FILE...;
  // prove asks them always, with its portfolio): none; z3 under the resource limit
  // prover.rlimit (the default of check and verify: deterministic); or the whole portfolio
  // of prover.backend (verify --prove).
  enum class Proving { none, effort, full };
  Proving proving = Proving::none;
  proofs::ProveOptions prover;                      // timeout, effort, back-end, portfolio
  // verify: the proof store whose proofs count (the parts' own, and the fixed-degree forms');
  // prove: the built-in one, for the claims that a claim cites (uses) and the run does not
  // judge (prove proves the parts themselves live). Null: none.
  std::shared_ptr<const proofs::ProofStore> store;
};

// The default --prove-effort of check and verify: z3's rlimit per encoding and part (about
// a second of z3's work on this machine; the same answer on every machine).
inline constexpr long kDefaultEffort = 1000000;
// The default wall-clock cap of check and verify per encoding and part, in seconds: z3 does
// not count every step of nlsat's algebra against its limit, and an attempt it cuts says so.
inline constexpr double kDefaultCap = 2;

// The ranges every command checks before any work: Error (bad-usage) naming the option.
void check_budget(long budget);
void check_effort(long rlimit);
void check_threads(int threads);
void check_seconds(double seconds);

// Seconds as the user typed them, for error messages: "0", "-1", "0.5".
std::string seconds_text(double s);

}  // namespace stabgeom::run
