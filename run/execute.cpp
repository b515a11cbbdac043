#include "run/execute.hpp"

#include <chrono>
#include <ctime>

#include "geom/error.hpp"
#include "reports/output.hpp"
#include "proofs/forms.hpp"
#include "run/cluster.hpp"
#include "run/prove_units.hpp"
#include "run/sampling.hpp"

namespace stabgeom::run {
namespace {

using Clock = std::chrono::steady_clock;

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return buf;
}

double since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

// A unit's wall time, as cluster::run measured it beside its result.
double unit_seconds(const Json& result) { return result.value("seconds", 0.0); }

// The time of the units a unit waited for (a verdict's pieces and runs, a part's provers):
// a claim's time is theirs and its verdict's.
double waited_seconds(const std::vector<Json>& inputs) {
  double t = 0;
  for (const auto& r : inputs) t += unit_seconds(r);
  return t;
}

// Every unit of a run, over the plan's units: each plan unit's own units (baseline pieces
// and search runs, or prover steps), then its verdict, which waits for them.
class Graph {
 public:
  enum class Slot { piece, search_run, prover, verdict };
  struct Unit {
    Slot slot;
    std::size_t of;  // the plan unit
    long index = 0;  // the piece, the run or the step
  };

  // `found`: by plan unit, the proof store's entry of its part (where a store is read).
  Graph(const Plan& plan, const Job& job, bool split_runs, const std::vector<proofs::ProofStore::Found>& found) : plan_(plan) {
    const std::vector<double> costs = plan.costs();
    if (proves_some(job)) steps_ = proofs::steps(proofs::strategy_of(job.options.prover), proofs::budget_of(job.options.prover));
    for (std::size_t p = 0; p < plan.units().size(); ++p) {
      // Every unit is sampled (the exact cross-check of any proof); a part in the claim
      // language is also asked of the provers, unless the store decided it already.
      const proofs::ProofStore::Found::Status stored = found.empty() ? proofs::ProofStore::Found::Status::none : found[p].status;
      const bool decided = stored == proofs::ProofStore::Found::Status::proved ||
                           (stored == proofs::ProofStore::Found::Status::undecided &&
                            job.options.proving == RunOptions::Proving::effort &&
                            (found[p].effort >= job.options.prover.rlimit || found[p].seconds >= job.options.prover.timeout));
      proved_.push_back(proves(job, plan.units()[p]) && !decided);
      std::vector<std::size_t> mine;
      const proofs::Claim& c = plan.claim_of(plan.units()[p]);
      const long points = proofs::baseline_points(c, job.options.budget);
      for (long k = 0; k < sampling::pieces(c, job.options.budget); ++k) {
        // A piece is expected to cost its share of the claim's points.
        const long size = std::min(proofs::kBaselinePiece, points - k * proofs::kBaselinePiece);
        mine.push_back(add({Slot::piece, p, k}, costs[p] * static_cast<double>(size) / static_cast<double>(points), {}));
      }
      if (split_runs) {
        const std::vector<std::size_t> pieces = mine;
        for (int r = 0; r < proofs::kSearchRuns; ++r) mine.push_back(add({Slot::search_run, p, r}, costs[p] / proofs::kSearchRuns, pieces));
      }
      if (proved_.back()) {
        std::vector<std::size_t> of_step;
        for (std::size_t k = 0; k < steps_.size(); ++k) {
          std::vector<std::size_t> waits;
          for (const auto i : steps_[k].unless_sat_of) waits.push_back(of_step[i]);
          of_step.push_back(add({Slot::prover, p, static_cast<long>(k)}, 2 * costs[p], std::move(waits)));
        }
        mine.insert(mine.end(), of_step.begin(), of_step.end());
      }
      verdict_.push_back(add({Slot::verdict, p}, costs[p], std::move(mine)));
    }
  }

  const Unit& unit(std::size_t u) const { return slots_[u]; }
  bool proved(std::size_t p) const { return proved_[p]; }
  const std::vector<proofs::Step>& steps() const { return steps_; }

  // The verdict unit's inputs split: pieces, runs, and prover answers (each in order).
  struct Inputs {
    std::vector<Json> pieces, runs, answers;
  };
  Inputs split(std::size_t u, const std::vector<Json>& all) const {
    Inputs in;
    for (std::size_t i = 0; i < all.size(); ++i) {
      const Slot s = slots_[units.after[u][i]].slot;
      (s == Slot::piece ? in.pieces : s == Slot::search_run ? in.runs : in.answers).push_back(all[i]);
    }
    return in;
  }

  // Every unit's wall time, for run.json.
  std::vector<reports::RunRecord::Work> work(const std::vector<Json>& results) const {
    std::vector<reports::RunRecord::Work> w;
    for (std::size_t u = 0; u < slots_.size() && u < results.size(); ++u) {
      const Unit& s = slots_[u];
      const Plan::Unit& unit = plan_.units()[s.of];
      std::string what = "verdict";
      int stage = 2;
      if (s.slot == Slot::piece) what = "baseline piece " + std::to_string(s.index), stage = 0;
      if (s.slot == Slot::search_run) what = "search run " + std::to_string(s.index), stage = 1;
      if (s.slot == Slot::prover) {
        const proofs::Step& step = steps_[static_cast<std::size_t>(s.index)];
        what = std::string(step.prover->kind()) + " (" + std::string(proofs::solve::to_string(step.prover->encoding())) + ")";
        stage = step.unless_sat_of.empty() ? 0 : 1;
      }
      w.push_back({plan_.claim_of(unit).id, unit.part ? unit.part->label : "", what, stage, unit_seconds(results[u])});
    }
    return w;
  }

  // By plan unit: the results of the verdict units.
  std::vector<Json> verdicts(std::vector<Json>& results) const {
    std::vector<Json> v;
    for (const auto u : verdict_) v.push_back(std::move(results[u]));
    return v;
  }

  cluster::Units units;

 private:
  static bool proves_some(const Job& job) { return job.kind == Kind::prove || job.options.proving != RunOptions::Proving::none; }
  static bool proves(const Job& job, const Plan::Unit& u) { return proves_some(job) && u.part != nullptr; }

  std::size_t add(Unit u, double cost, std::vector<std::size_t> after) {
    slots_.push_back(u);
    units.cost.push_back(cost);
    units.after.push_back(std::move(after));
    return slots_.size() - 1;
  }

  const Plan& plan_;
  std::vector<proofs::Step> steps_;
  std::vector<Unit> slots_;
  std::vector<bool> proved_;           // by plan unit
  std::vector<std::size_t> verdict_;   // by plan unit
};

}  // namespace

Result execute(const Job& job, Checkpoint* checkpoint, std::atomic<bool>* interrupt) {
  const RunOptions& o = job.options;
  const auto run_start = Clock::now();
  std::map<std::string, Rebuilt> resumed;
  std::vector<std::uint64_t> pending;  // indices into job.items of the claims to judge
  cluster::agree_setup([&] {
    if (cluster::rank() != 0) return;
    if (checkpoint) resumed = checkpoint->resume(job.items);
    for (std::size_t k = 0; k < job.items.size(); ++k)
      if (!resumed.count(job.items[k].claim->id)) pending.push_back(k);
  });
  cluster::share(pending);

  // Under MPI the ranks are the parallelism: one search thread each unless told otherwise.
  const int threads = o.threads == 0 && cluster::size() > 1 ? 1 : o.threads;
  const bool verify = job.kind == Kind::verify;
  const std::atomic<bool>* stop = verify ? interrupt : nullptr;
  // Under mpirun the NLopt runs are units too, unless --seconds limits the search as a whole.
  const bool split_runs = cluster::size() > 1 && o.method != proofs::Method::random && (!verify || o.seconds == 0);
  const bool search = o.method != proofs::Method::random;
  // prove and verify --prove write the solver inputs and the proof store's entries (--out).
  const bool writes_proofs = job.kind == Kind::prove || o.proving == RunOptions::Proving::full;
  const proofs::SearchOptions so{o.seed, o.budget, threads, verify ? o.seconds : 0, stop, verify && o.progress};
  proofs::ProveOptions po = o.prover;
  po.seed = o.seed, po.budget = o.budget, po.threads = threads;

  // verify and check read the proof store: each part's own stored entry, and the forms'
  // (in the plan); verify --prove and prove prove live.
  const proofs::ProofStore* store = job.kind != Kind::prove && o.proving != RunOptions::Proving::full && o.store ? o.store.get() : nullptr;
  Plan plan(job.items, pending, store);
  std::vector<proofs::ProofStore::Found> found;
  if (store)
    for (const auto& u : plan.units()) found.push_back(u.part ? store->lookup(*u.part) : proofs::ProofStore::Found{});
  Graph graph(plan, job, split_runs, found);
  cluster::Units& units = graph.units;
  units.interrupt = verify ? interrupt : nullptr;
  units.work = [&](std::size_t u, const std::vector<Json>& inputs) -> Json {
    const Graph::Unit& g = graph.unit(u);
    const Plan::Unit& unit = plan.units()[g.of];
    const proofs::Claim& c = plan.claim_of(unit);
    switch (g.slot) {
      case Graph::Slot::piece: return sampling::piece(c, g.index, {o.seed, o.budget, stop});
      case Graph::Slot::search_run: return sampling::search_run(c, so, inputs, static_cast<int>(g.index));
      case Graph::Slot::prover: return prove_units::answer(*unit.part, graph.steps(), static_cast<std::size_t>(g.index), inputs);
      case Graph::Slot::verdict: break;
    }
    if (job.kind != Kind::check_files) reports::fault_point("claim-judging");
    const auto start = Clock::now();
    const Graph::Inputs in = graph.split(u, inputs);
    proofs::Verdict v;
    std::vector<std::pair<std::string, std::string>> files;
    std::vector<proofs::StoredProof> stored;
    auto nothing_judged = [&] {
      if (in.pieces.empty()) return true;
      const proofs::BaselinePiece first = sampling::pieces_of(c, {in.pieces.front()}).front();
      return first.interrupted && first.instances == 0;
    };
    if (verify && interrupt && *interrupt && nothing_judged()) {
      v.id = c.id;
      v.verdict = proofs::Outcome::inconclusive;
      v.reason = "interrupted before this claim was judged";
      v.interrupted = true;
      v.seed = o.seed;
      v.budget = o.budget;
    } else {
      v = sampling::verdict(c, so, search, in.pieces, in.runs);
      if (graph.proved(g.of)) {
        v = prove_units::verdict(*unit.part, po, in.answers, writes_proofs ? &files : nullptr, writes_proofs ? &stored : nullptr, &v);
      } else {
        if (job.kind == Kind::prove && !unit.part)
          v.reason += "; not tried by a decision procedure: a C++ claim, not stated in the claim language";
        if (store && unit.part) v = proofs::with_stored(*unit.part, std::move(v), *store, found[g.of]);
      }
    }
    Json r = unit_result(plan.target_of(unit), c, v, waited_seconds(inputs) + since(start));
    if (writes_proofs) {
      auto f = Json::array();
      for (auto& [name, content] : files) f.push_back({name, content});
      r["files"] = std::move(f);
      auto p = Json::array();
      for (const auto& x : stored) p.push_back(proofs::to_json(x));
      r["stored"] = std::move(p);
    }
    return r;
  };
  // Each finished claim goes into the checkpoint at once; a claim cut short is not done:
  // a resumed run judges it again.
  units.done = [&](std::size_t u, const Json& result) {
    if (graph.unit(u).slot != Graph::Slot::verdict) return;
    const std::optional<std::size_t> k = plan.finished(graph.unit(u).of, result);
    if (!checkpoint || !k || plan.failed(*k) || plan.combined(*k).verdict.interrupted) return;
    checkpoint->record(*job.items[*k].claim, plan.entry(*k));
  };
  std::vector<Json> judged = cluster::run(units);

  Result result;
  if (cluster::rank() != 0) {
    result.coordinator = false;
    return result;
  }
  reports::RunRecord& run = result.record;
  run.work = graph.work(judged);
  plan.take(graph.verdicts(judged));
  // The merge, in the items' order: resumed entries and judged units alike.
  for (std::size_t k = 0; k < job.items.size(); ++k) {
    const auto it = resumed.find(job.items[k].claim->id);  // rebuilt and re-checked
    result.verdicts.push_back(it != resumed.end() ? it->second : plan.combined(k));
    result.files.push_back(it != resumed.end() ? std::vector<std::pair<std::string, std::string>>{} : plan.files(k));
    result.stored.push_back(it != resumed.end() ? std::vector<proofs::StoredProof>{} : plan.stored(k));
  }
  // A claim that uses others (its cited lemmas): their proofs as this run's verdicts show them,
  // else as the store does (the run's store, also where its parts are proved live: prove and
  // verify --prove).
  auto verdict_of = [&](const std::string& id) -> const proofs::Verdict* {
    for (const Rebuilt& r : result.verdicts)
      if (r.verdict.id == id && !r.verdict.interrupted) return &r.verdict;
    return nullptr;
  };
  for (std::size_t k = 0; k < job.items.size(); ++k)
    if (job.items[k].file) result.verdicts[k].verdict = proofs::with_uses(*job.items[k].file, result.verdicts[k].verdict, verdict_of, o.store.get());
  run.seed = o.seed, run.budget = o.budget, run.threads = o.threads;
  run.method = job.kind == Kind::prove ? proofs::Method::prove : o.method;
  run.prove = verify && o.proving == RunOptions::Proving::full;
  run.no_prove = verify && o.proving == RunOptions::Proving::none;
  const bool default_effort = job.kind != Kind::prove && o.prover.rlimit == kDefaultEffort;
  // prove always proves: its effort is in its rerun whatever `proving` says (verify's switch).
  const bool proving = job.kind == Kind::prove || o.proving != RunOptions::Proving::none;
  run.effort = !proving || default_effort ? 0 : o.prover.rlimit;
  run.timeout = o.prover.timeout, run.backend = o.prover.backend;
  run.seconds = since(run_start);
  run.started = utc_now();
  run.ranks = cluster::size();
  run.units = plan.unit_times();
  return result;
}

}  // namespace stabgeom::run
