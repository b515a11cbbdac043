// stabgeom under mpirun: wall time for 1 and 2 ranks against a plain run, in one run, and
// the strong-scaling bound for 8 … 256 ranks computed from the measured unit times.
//   build/bench/cluster_bench --benchmark_counters_tabular=true   (about 10 minutes on 2 cores)
//
// - Cluster/<workload>/plain, /mpirun-1, /mpirun-2: one run of the stabgeom executable
//   (the time is the whole process, mpirun's start included). Counters: speedup and
//   efficiency against the plain run of the same workload, measured just before.
//     verify-all:    verify --all (the default budget 200);
//     prove-all:     prove --all --timeout 2;
//     search-large:  verify nik22.lemma3 --budget 5000 (one claim: 20 baseline pieces and
//                    9 search runs under mpirun).
// - Bound/<workload>/<N>: from the work units of the 2-rank run (its run.json's
//   work_units: baseline pieces, search runs, provers, verdicts, each with its stage), the
//   makespan of longest-first list scheduling on N ranks, and the longest chain of units
//   that wait for each other (per claim or part, the longest unit of each stage, added).
//   speedup_bound = (sum of the unit times) / max(makespan, chain); it can never pass
//   sum / chain (counter chain_s, the longest chain named in the label).
#include <benchmark/benchmark.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <queue>
#include <string>
#include <unistd.h>
#include <vector>

namespace fs = std::filesystem;

namespace {

struct Workload {
  const char* name;
  std::string args;
};

const Workload kWorkloads[] = {
    {"verify-all", "verify --all"},
    {"prove-all", "prove --all --timeout 2"},
    {"search-large", "verify nik22.lemma3 --budget 5000"},
};

std::map<std::string, double> g_plain_seconds;             // workload -> plain wall time
struct WorkUnit {
  std::string owner;  // claim (part)
  int stage;
  double seconds;
};
std::map<std::string, std::vector<WorkUnit>> g_units;  // workload -> the 2-rank run's work units

std::string scratch(const std::string& name) { return (fs::temp_directory_path() / ("stabgeom-cluster-bench-" + name)).string(); }

double run_once(const std::string& command) {
  const auto start = std::chrono::steady_clock::now();
  const int rc = std::system((command + " > /dev/null 2>&1").c_str());
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (rc != 0) throw std::runtime_error("failed: " + command);
  return s;
}

void cluster(benchmark::State& state, const Workload& w, int ranks) {
  const std::string out = scratch(std::string(w.name) + "-" + std::to_string(ranks));
  fs::remove_all(out);
  std::string launcher;
  if (ranks > 0)
    launcher = std::string("'") + MPIEXEC + "'" + (::geteuid() == 0 ? " --allow-run-as-root" : "") +
               " --oversubscribe -n " + std::to_string(ranks) + " ";
  const std::string command = launcher + "'" + STABGEOM_EXE + "' " + w.args + " --out '" + out + "'";
  double seconds = 0;
  for (auto _ : state) {
    seconds = run_once(command);
    state.SetIterationTime(seconds);
  }
  if (ranks == 0) {
    g_plain_seconds[w.name] = seconds;
  } else if (const auto it = g_plain_seconds.find(w.name); it != g_plain_seconds.end()) {
    state.counters["speedup"] = it->second / seconds;
    state.counters["efficiency"] = it->second / seconds / ranks;
  }
  if (ranks == 2) {  // the units as they are shared out
    std::ifstream in(out + "/run.json");
    const auto run = nlohmann::json::parse(in);
    auto& units = g_units[w.name];
    units.clear();
    for (const auto& t : run["work_units"]) {
      const std::string part = t["part"].get<std::string>();
      units.push_back({t["claim"].get<std::string>() + (part.empty() ? "" : " (" + part + ")"), t["stage"].get<int>(),
                       t["seconds"].get<double>()});
    }
  }
  fs::remove_all(out);
}

// Longest-first list scheduling of the unit times on n ranks: the makespan.
double makespan(std::vector<double> t, int n) {
  std::sort(t.rbegin(), t.rend());
  std::priority_queue<double, std::vector<double>, std::greater<double>> load;
  for (int k = 0; k < n; ++k) load.push(0);
  for (const double x : t) {
    const double least = load.top();
    load.pop();
    load.push(least + x);
  }
  double m = 0;
  while (!load.empty()) m = std::max(m, load.top()), load.pop();
  return m;
}

void bound(benchmark::State& state, const Workload& w, int ranks) {
  const auto it = g_units.find(w.name);
  if (it == g_units.end() || it->second.empty()) {
    state.SkipWithError("run Cluster/<workload>/mpirun-2 first (same filter)");
    return;
  }
  std::vector<double> t;
  double sum = 0;
  std::map<std::string, std::map<int, double>> stages;  // owner -> stage -> its longest unit
  for (const auto& u : it->second) {
    t.push_back(u.seconds), sum += u.seconds;
    double& longest = stages[u.owner][u.stage];
    longest = std::max(longest, u.seconds);
  }
  std::pair<double, std::string> chain{0, ""};
  for (const auto& [owner, by_stage] : stages) {
    double c = 0;
    for (const auto& [stage, s] : by_stage) c += s;
    chain = std::max(chain, {c, owner});
  }
  double m = 0;
  for (auto _ : state) benchmark::DoNotOptimize(m = makespan(t, ranks));
  state.counters["units"] = static_cast<double>(t.size());
  state.counters["work_s"] = sum;
  state.counters["makespan_s"] = m;
  state.counters["chain_s"] = chain.first;
  state.counters["speedup_bound"] = sum / std::max(m, chain.first);
  state.SetLabel("longest chain: " + chain.second);
}

const int kRegistered = [] {
  for (const Workload& w : kWorkloads) {
    const std::string base = std::string("Cluster/") + w.name;
    benchmark::RegisterBenchmark((base + "/plain").c_str(), [&w](benchmark::State& s) { cluster(s, w, 0); })
        ->Iterations(1)->UseManualTime()->Unit(benchmark::kSecond);
    for (const int n : {1, 2})
      benchmark::RegisterBenchmark((base + "/mpirun-" + std::to_string(n)).c_str(), [&w, n](benchmark::State& s) { cluster(s, w, n); })
          ->Iterations(1)->UseManualTime()->Unit(benchmark::kSecond);
    for (const int n : {8, 16, 32, 64, 128, 256})
      benchmark::RegisterBenchmark((std::string("Bound/") + w.name + "/" + std::to_string(n)).c_str(),
                                   [&w, n](benchmark::State& s) { bound(s, w, n); });
  }
  return 0;
}();

}  // namespace

BENCHMARK_MAIN();
