// The counterexample search: NLopt maximises a claim's floating violation margin over its
// normalised parameter space; every candidate is then rationalised and re-checked by the
// claim's exact evaluation, which shares nothing with the floating path. Found
// certificates are shrunk (certify.hpp).
//
// The space: each free parameter mapped from u in [0, 1], log-scaled for positive ranges
// (linear when the parameter says so; integers by floor). The portfolio: first a seeded
// uniform scan of the margin (an eighth of the budget: violations that are not thin cost
// what random sampling pays for them, at the margin's price), then GN_DIRECT_L,
// GN_CRS2_LM, GN_ISRES and G_MLSL_LDS with LN_SBPLX, each restarted from seeded random
// points, each run with its own nlopt::opt and its own seed (NLopt's generator is
// thread-local). Every candidate is certified as rounded and as projected onto each of
// the claim's boundary manifolds (Claim::boundaries). Runs are spread over threads and merged in run order, so the result
// depends on the seed and the budget only, not on the thread count — unless the time
// budget or an interrupt cuts runs short.
#pragma once

#include <atomic>
#include <cstdint>
#include <optional>
#include <vector>

#include "proofs/verify.hpp"

namespace stabgeom::proofs {

struct SearchOptions {
  std::uint64_t seed = 1;
  long budget = 200;      // exact random points, and 20x as many margin evaluations
  int threads = 0;        // 0: all cores
  double seconds = 0;     // wall-clock limit per claim (0: none)
  // Set asynchronously (a signal handler) to stop cleanly: the verdict keeps what was found.
  const std::atomic<bool>* interrupt = nullptr;
  bool progress = false;  // a live line on stderr
  // Run the exact random baseline first (verify's behaviour). Off: the NLopt search alone,
  // also for proved claims (benchmarks compare the two methods this way).
  bool baseline = true;
  // Search a claim that the baseline refuted too, for its worst case (Verdict::worst_case:
  // the runs then maximise the margin instead of stopping at a positive one); the
  // certificate stays the baseline's.
  bool worst_case = true;
};

// The default method: the seeded random baseline (budget exact points), then, when the
// claim has a margin, the NLopt search (20 x budget evaluations). Verdict as in verify.hpp,
// with method "search" (or "random" without a margin) and the search's statistics, and the
// search's worst case (Verdict::worst_case).
Verdict verify_search(const Claim& claim, const SearchOptions& options);

// The NLopt runs of a search: kSearchRuns of them (the uniform scan, then the eight NLopt
// starts), each deterministic given the claim, the options and whether the baseline
// refuted the claim. What a run found:
inline constexpr int kSearchRuns = 9;
struct SearchRunResult {
  std::vector<std::vector<double>> candidates;  // points u in [0, 1]^free with a positive margin
  std::vector<long> candidate_at;               // the run's evaluation count at each
  double best = 0;                              // the largest margin, at best_u
  std::vector<double> best_u;
  long best_at = 0;
  long evaluations = 0;
};

// The part of verify_search after the baseline, from the baseline's verdict (that of
// verify_random, or of baseline_verdict over its pieces; an empty Verdict when
// options.baseline is off). With `runs`, the runs' results computed apart (search_run),
// in run order, instead of running them: the same verdict.
Verdict search_after(const Claim& claim, const SearchOptions& options, Verdict baseline,
                     const std::vector<SearchRunResult>* runs = nullptr);

// Run r of the search after a baseline that refuted the claim or not, for sharing the runs
// out (cli/cluster.hpp); nullopt where search_after makes no run r. With options.seconds
// the limit is per run, not per claim.
std::optional<SearchRunResult> search_run(const Claim& claim, const SearchOptions& options, bool refuted_by_baseline, int r);

}  // namespace stabgeom::proofs
