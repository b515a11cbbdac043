// The counterexample search against seeded random sampling.
//   build/bench/search_bench                      (all of it, about 3 minutes on 2 cores)
//   build/bench/search_bench --benchmark_filter=Planted
//
// - MarginRate/<claim>: margin evaluations per second (items_per_second), at seeded
//   points of the normalised space, for every claim with a margin.
// - FirstCertificate/<claim>/<method>, for the refutable claims with a margin:
//   random: exact points drawn by `verify --method random` up to the first violation;
//   search: margin evaluations of the NLopt portfolio alone (no exact baseline), counted
//   in run order, up to the candidate that the exact check certified. Both at the same
//   budget: 4000 evaluations (budget 200). Counters: evaluations, found (0/1); the time
//   is the whole call, certification and shrinking included.
// - Planted/<k>/<method>: a true statement with a box of measure 10^-k carved out of
//   [0, 1]^4 (k = 2..6). Its margin is the signed l-inf distance to the box, and a decoy:
//   a broad basin elsewhere whose peak stays just below 0, which wins everywhere except
//   near the box; so the margin guides only near the violation, as real margins do.
//   Same counters; the search also at 10 x the budget (search-10x), random at 100 x
//   (random-100x).
#include <benchmark/benchmark.h>

#include <cmath>
#include <string>

#include "proofs/claim.hpp"
#include "proofs/claim_file.hpp"
#include "proofs/search.hpp"
#include "proofs/verify.hpp"

namespace proofs = stabgeom::proofs;
using stabgeom::Q;

namespace {

constexpr long kBudget = 200;             // verify's default: 20 x 200 margin evaluations
constexpr long kEvaluations = 20 * kBudget;

// x in [0, 1]^4 does not lie in the open box |x_i - c_i| < h, whose measure is 10^-k.
proofs::Claim planted(int k) {
  proofs::Claim c;
  c.id = "planted." + std::to_string(k);
  c.source = "bench";
  c.statement = "x is not in a box of measure 10^-" + std::to_string(k);
  c.reading = c.statement;
  c.normalisation = "none";
  for (const char* name : {"x1", "x2", "x3", "x4"}) c.parameters.push_back({name, Q(0), Q(1), true});
  // Centres away from the thirds and halves that DIRECT and grids visit first.
  static const Q centre[4] = {Q("7236/10000"), Q("3819/10000"), Q("6180/10000"), Q("2764/10000")};
  const double side = std::pow(10.0, -k / 4.0);
  const Q half(side / 2);  // exact: a double is a dyadic rational
  c.evaluate = [half](const proofs::Point& p) {
    proofs::Evaluation e;
    bool inside = true;
    for (int i = 0; i < 4; ++i) inside = inside && abs(p[static_cast<std::size_t>(i)] - centre[i]) < half;
    e.conclusion = inside ? proofs::Truth::no : proofs::Truth::yes;
    e.detail = inside ? "inside the box" : "outside the box";
    return e;
  };
  const double h = stabgeom::to_double(half);
  c.margin = [h](const std::vector<double>& v) {
    static const double decoy[4] = {0.25, 0.75, 0.30, 0.70};
    double d = 0, e = 0;
    for (int i = 0; i < 4; ++i) {
      const auto j = static_cast<std::size_t>(i);
      d = std::max(d, std::abs(v[j] - stabgeom::to_double(centre[i])));
      e = std::max(e, std::abs(v[j] - decoy[i]));
    }
    return std::max(h - d, -h / 4 - e / 4);
  };
  return c;
}

void report(benchmark::State& state, const proofs::Verdict& v, long evaluations) {
  const bool found = v.verdict == stabgeom::proofs::Outcome::refuted;
  state.counters["found"] = found ? 1 : 0;
  state.counters["evaluations"] = static_cast<double>(found ? evaluations : -1);
}

void first_random(benchmark::State& state, const proofs::Claim& c, long evaluations = kEvaluations) {
  proofs::Verdict v;
  for (auto _ : state) v = proofs::verify_random(c, {1, evaluations});
  report(state, v, v.instances);
}

void first_search(benchmark::State& state, const proofs::Claim& c, long budget = kBudget) {
  proofs::Verdict v;
  proofs::SearchOptions o;
  o.seed = 1, o.budget = budget, o.baseline = false;
  for (auto _ : state) v = proofs::verify_search(c, o);
  report(state, v, v.evaluations_to_certificate);
}

void margin_rate(benchmark::State& state, const proofs::Claim& c) {
  std::vector<double> v;
  std::uint64_t x = 0x9e3779b97f4a7c15ULL;
  for (auto _ : state) {
    state.PauseTiming();
    v.clear();
    for (const auto& p : c.parameters) {
      x ^= x << 13, x ^= x >> 7, x ^= x << 17;
      v.push_back(proofs::parameter_at(p, static_cast<double>(x >> 11) * 0x1.0p-53));
    }
    state.ResumeTiming();
    benchmark::DoNotOptimize(c.margin(v));
  }
  state.SetItemsProcessed(state.iterations());
}

// The catalogue's refuted claims that have a margin (README's verdict table).
const char* const kRefutable[] = {
    "nik23.stodola",           "nik22.n5.lemma2.necessary", "nik22.n6.lemma2.necessary",
    "nik22.n5.a2a1.existence.sufficient", "nik23.example3.sufficient", "nik23.lemma3_2.sufficient",
    "nik23.ineq3_8.sufficient", "nik23.thm3_3.hb.sufficient", "nik23.sec2a.disconnected"};

void register_all() {
  for (const auto& c : proofs::catalogue())
    if (c.margin)
      benchmark::RegisterBenchmark(("MarginRate/" + c.id).c_str(), [&c](benchmark::State& s) { margin_rate(s, c); })
          ->Unit(benchmark::kMicrosecond)
          ->MinTime(0.2);
  for (const char* id : kRefutable) {
    const proofs::Claim* c = proofs::find_claim(id);
    if (!c) continue;
    // A data claim is judged per degree: its n = 5 instance stands in for it, the degree
    // of the benchmark's earlier rows.
    if (c->parts)
      for (const auto& inst : c->parts->instances)
        if (inst.families.size() == 1 && inst.families[0].second == 5) c = &inst.parts.front().claim;
    benchmark::RegisterBenchmark(("FirstCertificate/" + std::string(id) + "/random").c_str(),
                                 [c](benchmark::State& s) { first_random(s, *c); })
        ->Iterations(1)->UseRealTime()->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("FirstCertificate/" + std::string(id) + "/search").c_str(),
                                 [c](benchmark::State& s) { first_search(s, *c); })
        ->Iterations(1)->UseRealTime()->Unit(benchmark::kMillisecond);
  }
  static std::vector<proofs::Claim> planted_claims;
  for (int k = 2; k <= 6; ++k) planted_claims.push_back(planted(k));
  for (const auto& c : planted_claims) {
    const std::string k = c.id.substr(c.id.find('.') + 1);
    benchmark::RegisterBenchmark(("Planted/" + k + "/random").c_str(), [&c](benchmark::State& s) { first_random(s, c); })
        ->Iterations(1)->UseRealTime()->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("Planted/" + k + "/search").c_str(), [&c](benchmark::State& s) { first_search(s, c); })
        ->Iterations(1)->UseRealTime()->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("Planted/" + k + "/search-10x").c_str(),
                                 [&c](benchmark::State& s) { first_search(s, c, 10 * kBudget); })
        ->Iterations(1)->UseRealTime()->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("Planted/" + k + "/random-100x").c_str(),
                                 [&c](benchmark::State& s) { first_random(s, c, 100 * kEvaluations); })
        ->Iterations(1)->UseRealTime()->Unit(benchmark::kMillisecond);
  }
}

}  // namespace

// The catalogue registers itself during static initialisation, so the benchmarks that
// look claims up are registered here, after it.
int main(int argc, char** argv) {
  register_all();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
