#include "proofs/search.hpp"

#include <nlopt.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <thread>
#include <unistd.h>

#include "geom/error.hpp"
#include "geom/stop.hpp"
#include "proofs/certify.hpp"

namespace stabgeom::proofs {
namespace {

using Clock = std::chrono::steady_clock;

// The free parameters and the map u in [0, 1] -> value.
struct Space {
  std::vector<std::size_t> free;  // indices into the claim's parameters
  const Claim* claim = nullptr;
  std::vector<double> values(const std::vector<double>& u) const {
    std::vector<double> v;
    for (const auto& p : claim->parameters) v.push_back(to_double(p.lo));
    for (std::size_t k = 0; k < free.size(); ++k) v[free[k]] = parameter_at(claim->parameters[free[k]], u[k]);
    return v;
  }
};

// One optimisation run: its algorithm, seed, start, and what it found.
struct Run {
  bool scan = false;  // a seeded uniform scan of the margin instead of an NLopt algorithm
  nlopt::algorithm algorithm;
  std::uint64_t seed;
  long budget;
  std::vector<double> start;
  std::vector<std::vector<double>> candidates;  // u with a positive margin, first ones
  std::vector<long> candidate_at;                // the run's evaluation count at each
  double best = -HUGE_VAL;
  std::vector<double> best_u;
  bool maximise = false;  // seek the largest margin, not the first positive one
  long best_at = 0;
  long evaluations = 0;
};

struct Shared {
  const Space* space;
  Run* run;
  Clock::time_point deadline;
  bool has_deadline;
  const std::atomic<bool>* interrupt;
  std::atomic<long>* total_evaluations;
  std::atomic<bool>* stop;
};

double objective(unsigned n, const double* x, double* grad, void* data) {
  (void)grad;
  auto* s = static_cast<Shared*>(data);
  if ((s->interrupt && s->interrupt->load()) || s->stop->load() || (s->has_deadline && Clock::now() > s->deadline))
    throw nlopt::forced_stop();
  const std::vector<double> u(x, x + n);
  double m = -HUGE_VAL;
  try {
    m = s->space->claim->margin(s->space->values(u));
  } catch (const InternalError&) {
    throw;  // NLopt passes it on (nlopt::opt rethrows what the objective throws)
  } catch (const std::exception&) {
    m = -HUGE_VAL;  // a point where the floating margin fails: no candidate
  }
  if (!std::isfinite(m)) m = -1e300;
  ++s->run->evaluations;
  ++*s->total_evaluations;
  if (m > s->run->best) {
    s->run->best = m;
    s->run->best_u = u;
    s->run->best_at = s->run->evaluations;
  }
  if (m > 0 && s->run->candidates.size() < 8) {
    s->run->candidates.push_back(u);
    s->run->candidate_at.push_back(s->run->evaluations);
  }
  return m;
}

void execute(Run& run, const Space& space, Shared shared) {
  shared.run = &run;
  if (run.scan) {
    // Uniform points, as random sampling draws them (a parameter's boundary cases in a
    // quarter of the draws) but through the cheap margin; stops at the first positive one
    // (the other runs still follow, in run order).
    std::uint64_t x = run.seed | 1;
    auto next = [&] {
      x ^= x << 13, x ^= x >> 7, x ^= x << 17;
      return x;
    };
    std::vector<double> u(space.free.size());
    try {
      for (long k = 0; k < run.budget && (run.maximise || run.candidates.empty()); ++k) {
        for (std::size_t i = 0; i < u.size(); ++i) {
          const Parameter& par = space.claim->parameters[space.free[i]];
          u[i] = static_cast<double>(next() >> 11) * 0x1.0p-53;
          if (!par.special.empty() && next() % 4 == 0)
            u[i] = parameter_u(par, to_double(par.special[next() % par.special.size()]));
        }
        objective(static_cast<unsigned>(u.size()), u.data(), nullptr, &shared);
      }
    } catch (const nlopt::forced_stop&) {
    }
    return;
  }
  nlopt::srand(static_cast<unsigned long>(run.seed));
  const unsigned n = static_cast<unsigned>(space.free.size());
  nlopt::opt opt(run.algorithm, n);
  opt.set_lower_bounds(std::vector<double>(n, 0.0));
  opt.set_upper_bounds(std::vector<double>(n, 1.0));
  opt.set_max_objective(objective, &shared);
  opt.set_maxeval(static_cast<int>(std::max(10L, run.budget / 2)));
  if (!run.maximise) opt.set_stopval(1e-300);  // any positive margin: a candidate to certify
  if (run.algorithm == nlopt::G_MLSL_LDS) {
    nlopt::opt local(nlopt::LN_SBPLX, n);
    local.set_xtol_rel(1e-6);
    local.set_maxeval(static_cast<int>(std::max(10L, run.budget / 8)));
    opt.set_local_optimizer(local);
  }
  if (run.algorithm == nlopt::GN_ISRES || run.algorithm == nlopt::GN_CRS2_LM)
    opt.set_population(static_cast<unsigned>(std::max<unsigned>(10 * (n + 1), 20)));
  std::vector<double> x = run.start;
  double f = 0;
  auto optimize = [&](nlopt::opt& o) {
    try {
      o.optimize(x, f);
      return true;
    } catch (const nlopt::forced_stop&) {
      return false;
    } catch (const InternalError&) {
      throw;
    } catch (const std::exception&) {
      return true;  // roundoff limits and the like: keep what the run saw
    }
  };
  // The global phase takes half the run's budget (set above); a local polish from the
  // best point seen takes the rest, when nothing is found yet.
  if (!optimize(opt) || (!run.candidates.empty() && !run.maximise) || run.best_u.empty()) return;
  nlopt::opt polish(nlopt::LN_SBPLX, n);
  polish.set_lower_bounds(std::vector<double>(n, 0.0));
  polish.set_upper_bounds(std::vector<double>(n, 1.0));
  polish.set_max_objective(objective, &shared);
  polish.set_maxeval(static_cast<int>(std::max(10L, run.budget - run.evaluations)));
  if (!run.maximise) polish.set_stopval(1e-300);
  polish.set_xtol_abs(1e-12);
  polish.set_initial_step(std::vector<double>(n, 1e-2));
  x = run.best_u;
  optimize(polish);
}

}  // namespace

Verdict verify_search(const Claim& claim, const SearchOptions& o) {
  // The exact random baseline first: its points are decided exactly.
  return search_after(claim, o, o.baseline ? verify_random(claim, {o.seed, o.budget, o.interrupt}) : Verdict{});
}

namespace {

// The runs on `o.threads` threads (0: all cores), with a live progress line on a terminal.
void run_threads(std::vector<Run>& runs, const Space& space, const Shared& shared, const SearchOptions& o, const Claim& claim,
                 long total, Clock::time_point begin) {
  const std::atomic<long>& evaluations = *shared.total_evaluations;
  const unsigned threads = o.threads > 0 ? static_cast<unsigned>(o.threads)
                                         : std::max(1u, std::thread::hardware_concurrency());
  std::vector<std::thread> pool;
  for (unsigned t = 0; t < std::min<unsigned>(threads, static_cast<unsigned>(runs.size())); ++t)
    pool.emplace_back([&, t] {
      for (std::size_t i = t; i < runs.size(); i += threads) execute(runs[i], space, shared);
    });
  // Progress on a terminal, from this thread, while the runs work.
  const bool live = o.progress && isatty(2);
  std::atomic<bool> done{false};
  std::thread ticker;
  if (live)
    ticker = std::thread([&] {
      while (!done.load()) {
        const double el = std::chrono::duration<double>(Clock::now() - begin).count();
        const long ev = evaluations.load();
        const double eta = ev > 0 ? el * (static_cast<double>(total) / static_cast<double>(ev) - 1) : 0;
        std::fprintf(stderr, "\r%s: %ld/%ld evaluations, %.1f s, about %.0f s left   ", claim.id.c_str(), ev, total, el,
                     std::max(0.0, eta));
        std::this_thread::sleep_for(std::chrono::milliseconds(200));
      }
    });
  for (auto& th : pool) th.join();
  done = true;
  if (ticker.joinable()) {
    ticker.join();
    std::fprintf(stderr, "\r%*s\r", 80, "");
  }
}

// The space and the runs that search_after makes after a baseline; nullopt where it does
// not search (see search_after for when).
struct SearchPlan {
  Space space;
  std::vector<Run> runs;
};

bool searches(const Claim& claim, const SearchOptions& o, bool refuted_by_baseline) {
  return !((refuted_by_baseline && !o.worst_case) || !claim.margin || (claim.proof && o.baseline));
}

std::optional<SearchPlan> plan_search(const Claim& claim, const SearchOptions& o, bool refuted_by_baseline) {
  if (!searches(claim, o, refuted_by_baseline)) return std::nullopt;
  SearchPlan plan;
  Space& space = plan.space;
  space.claim = &claim;
  for (std::size_t i = 0; i < claim.parameters.size(); ++i)
    if (claim.parameters[i].lo != claim.parameters[i].hi) space.free.push_back(i);
  if (space.free.empty()) return std::nullopt;

  // The portfolio, restarted from seeded random points.
  const nlopt::algorithm portfolio[] = {nlopt::GN_DIRECT_L, nlopt::GN_CRS2_LM, nlopt::GN_ISRES, nlopt::G_MLSL_LDS};
  const long total = 20 * o.budget;
  const int starts = kSearchRuns - 1;
  std::vector<Run>& runs = plan.runs;
  std::uint64_t state = o.seed * 0x9e3779b97f4a7c15ULL + 0x632be59bd9b4e019ULL;
  auto next = [&] {
    state ^= state << 13, state ^= state >> 7, state ^= state << 17;
    return state;
  };
  {
    // Run 0: a uniform scan of the margin, an eighth of the budget, so that violations that
    // are not thin cost about what random sampling pays for them.
    Run r;
    r.scan = true;
    r.algorithm = nlopt::GN_DIRECT_L;  // unused
    r.seed = next();
    r.budget = std::max(20L, total / starts);
    r.maximise = refuted_by_baseline;
    runs.push_back(std::move(r));
  }
  for (int s = 0; s < starts; ++s) {
    Run r;
    r.algorithm = portfolio[s % 4];
    r.seed = next();
    r.budget = std::max(20L, total / starts);
    for (std::size_t k = 0; k < space.free.size(); ++k) r.start.push_back(static_cast<double>(next() >> 11) * 0x1.0p-53);
    r.maximise = refuted_by_baseline;
    runs.push_back(std::move(r));
  }
  return plan;
}

}  // namespace

std::optional<SearchRunResult> search_run(const Claim& claim, const SearchOptions& o, bool refuted_by_baseline, int r) {
  auto plan = plan_search(claim, o, refuted_by_baseline);
  if (!plan || r < 0 || static_cast<std::size_t>(r) >= plan->runs.size()) return std::nullopt;
  std::atomic<long> evaluations{0};
  std::atomic<bool> stop{false};
  Shared shared{&plan->space, nullptr,
                Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(o.seconds)),
                o.seconds > 0, o.interrupt, &evaluations, &stop};
  Run& run = plan->runs[static_cast<std::size_t>(r)];
  execute(run, plan->space, shared);
  return SearchRunResult{run.candidates, run.candidate_at, run.best, run.best_u, run.best_at, run.evaluations};
}

namespace {

// The exact part of a search after its runs: the worst case evaluated, then every
// candidate certified in run order, on this thread (the exact code is not thread-safe),
// until one refutes the claim or `cut` says the run is stopped.
void certify(const Claim& claim, const Space& space, const std::vector<Run>& runs, bool refuted_by_baseline,
             const std::function<bool()>& cut, Verdict& v) {
  // The worst case: the largest margin of all runs (the first run on ties), evaluated exactly.
  // (A run's best_u is set as soon as it evaluates anything: margins are clamped finite.)
  const Run* worst = nullptr;
  for (const Run& r : runs)
    if (!r.best_u.empty() && (!worst || r.best > worst->best)) worst = &r;
  if (worst) {
    const Point p = rationalise(claim, space.values(worst->best_u), 24);
    try {
      v.worst_case = Certificate{p, claim.evaluate(p), check_command(claim, p)};
      v.worst_margin = worst->best;
    } catch (const Error&) {
      // Outside the claim's domain after rounding: no worst case to show.
    }
  }

  if (refuted_by_baseline) return;  // the baseline's certificate stands

  // Certification, in run order, on this thread (the exact code is not thread-safe).
  long before = 0;  // margin evaluations of the runs before this one
  for (const Run& r : runs) {
    std::vector<std::vector<double>> cands = r.candidates;
    std::vector<long> at = r.candidate_at;
    if (!r.best_u.empty()) cands.push_back(r.best_u), at.push_back(r.best_at);
    for (std::size_t ci = 0; ci < cands.size(); ++ci) {
      if (cut()) {
        v.interrupted = true;
        return;
      }
      const auto& u = cands[ci];
      // Coarse rationals first (short certificates), finer ones for narrow violations.
      // The point itself at several precisions, then its projections onto the boundary
      // manifolds, where the violations of non-strict claims live.
      std::vector<Point> tries;
      for (int bits : {12, 24, 40, 53}) tries.push_back(rationalise(claim, space.values(u), bits));
      for (const Boundary& b : claim.boundaries)
        for (int bits : {12, 53})
          if (auto q = b.project(rationalise(claim, space.values(u), bits))) tries.push_back(*q);
      for (const Point& p : tries) {
        Evaluation e;
        try {
          e = claim.evaluate(p);
        } catch (const Error&) {
          continue;
        }
        if (!e.violated()) continue;
        v.verdict = Outcome::refuted;
        v.strength = Strength::none;
        v.evaluations_to_certificate = before + at[ci];
        v.found = Certificate{p, e, check_command(claim, p)};
        v.certificate = certificate_at(claim, shrink(claim, p));
        v.reason = v.certificate->evaluation.detail;
        refute_degree(claim, v);
        return;
      }
    }
    before += r.evaluations;
  }
}

}  // namespace

Verdict search_after(const Claim& claim, const SearchOptions& o, Verdict v, const std::vector<SearchRunResult>* given) {
  if (v.interrupted) return v;
  if (!o.baseline) {
    v.id = claim.id, v.seed = o.seed, v.budget = o.budget, v.verdict = Outcome::confirmed, v.strength = Strength::no_counterexample;
    v.reason = "search only (no exact baseline)";
  }
  const bool refuted_by_baseline = v.verdict == Outcome::refuted;
  if (!searches(claim, o, refuted_by_baseline)) {
    if (!claim.margin) v.no_margin = true;
    return v;
  }
  v.method = Method::search;
  auto plan = plan_search(claim, o, refuted_by_baseline);
  if (!plan) return v;
  const Space& space = plan->space;
  std::vector<Run>& runs = plan->runs;
  const long total = 20 * o.budget;
  std::atomic<long> evaluations{0};
  std::atomic<bool> stop{false};
  const auto begin = Clock::now();
  Shared shared{&space, nullptr, begin + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(o.seconds)),
                o.seconds > 0, o.interrupt, &evaluations, &stop};
  if (given) {  // the runs ran elsewhere (search_run): their results, in run order
    STABGEOM_CHECK(given->size() == runs.size(), "a search was given " + std::to_string(given->size()) + " runs' results");
    for (std::size_t i = 0; i < runs.size(); ++i) {
      const SearchRunResult& g = (*given)[i];
      Run& r = runs[i];
      r.candidates = g.candidates, r.candidate_at = g.candidate_at, r.best = g.best, r.best_u = g.best_u;
      r.best_at = g.best_at, r.evaluations = g.evaluations;
      evaluations += g.evaluations;
    }
  } else {
    run_threads(runs, space, shared, o, claim, total, begin);
  }
  v.evaluations = evaluations.load();
  // The rest is exact work, bounded too: a stop or the --seconds deadline cuts it between
  // candidates, and inside one long evaluation (poll_stop in the exact loops).
  auto cut = [&] { return (o.interrupt && o.interrupt->load()) || (o.seconds > 0 && Clock::now() > shared.deadline); };
  v.interrupted = cut();
  std::optional<StopDeadline> bounded;
  if (o.seconds > 0) bounded.emplace(shared.deadline);
  try {
    certify(claim, space, runs, refuted_by_baseline, cut, v);
  } catch (const Stopped&) {
    v.interrupted = true;
  }
  if (refuted_by_baseline || v.verdict == Outcome::refuted) return v;
  const Run* worst = nullptr;
  for (const Run& r : runs)
    if (!r.best_u.empty() && (!worst || r.best > worst->best)) worst = &r;

  const double best = worst ? worst->best : -HUGE_VAL;
  if (v.interrupted && v.verdict != Outcome::refuted) {
    v.verdict = Outcome::inconclusive;
    v.strength = Strength::none;
    v.degrees.clear();
    v.reason = "interrupted after " + std::to_string(v.evaluations) + " margin evaluations; no certificate yet";
    return v;
  }
  char best_text[32];
  std::snprintf(best_text, sizeof best_text, "%.3g", best);
  v.reason += "; the NLopt search (" + std::to_string(v.evaluations) + " margin evaluations, best margin " + best_text +
              ") found no candidate that survives the exact check";
  if (v.worst_case)
    v.reason += "; worst case at " + format_point(claim, v.worst_case->point) + " (hypothesis " +
                std::string(to_string(v.worst_case->evaluation.hypothesis)) + ", conclusion " +
                std::string(to_string(v.worst_case->evaluation.conclusion)) + " exactly)";
  return v;
}

}  // namespace stabgeom::proofs
