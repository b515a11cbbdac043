// What a run is asked to do, independently of the command that asked: the options of
// verify, check FILE... and prove that reach the engine (run/execute.hpp), the checkpoint
// (run/checkpoint.hpp) and the run record.
#pragma once

#include <cstdint>
#include <string>

#include "proofs/method.hpp"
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
  bool prove = false;                               // verify --prove: parts in the claim language go to the provers
  proofs::ProveOptions prover;                      // timeout, back-end, portfolio (prove, verify --prove)
};

// The ranges every command checks before any work: Error (bad-usage) naming the option.
void check_budget(long budget);
void check_threads(int threads);
void check_seconds(double seconds);

// Seconds as the user typed them, for error messages: "0", "-1", "0.5".
std::string seconds_text(double s);

}  // namespace stabgeom::run
