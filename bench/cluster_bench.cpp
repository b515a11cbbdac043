// stabgeom under mpirun: wall time for 1 and 2 ranks against a plain run, in one run, and
// the strong-scaling bound for 8 … 256 ranks computed from the measured unit times.
//   build/bench/cluster_bench --benchmark_counters_tabular=true   (about 10 minutes on 2 cores)
//
// - Cluster/<workload>/plain, /mpirun-1, /mpirun-2: one run of the stabgeom executable
//   (the time is the whole process, mpirun's start included). Counters: speedup and
//   efficiency against the plain run of the same workload, measured just before.
//     verify-all:    verify --all (the default budget 200);
//     prove-all:     prove --all --timeout 2;
//     search-large:  verify nik22.lemma3 --budget 5000 (one claim: one unit).
// - Bound/<workload>/<N>: from the unit times of the plain run (its run.json: one time
//   per work unit, a claim or one part of a claim judged in parts), the makespan of longest-first list scheduling on N ranks, and
//   speedup_bound = (sum of the unit times) / makespan; it can never pass
//   sum / longest unit (counter longest_s, the longest unit named in the label).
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
std::map<std::string, std::vector<std::pair<double, std::string>>> g_units;  // workload -> unit times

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
    std::ifstream in(out + "/run.json");
    const auto run = nlohmann::json::parse(in);
    auto& units = g_units[w.name];
    units.clear();
    for (const auto& t : run["units"]) {
      const std::string part = t["part"].get<std::string>();
      units.push_back({t["seconds"].get<double>(), t["claim"].get<std::string>() + (part.empty() ? "" : " (" + part + ")")});
    }
  } else if (const auto it = g_plain_seconds.find(w.name); it != g_plain_seconds.end()) {
    state.counters["speedup"] = it->second / seconds;
    state.counters["efficiency"] = it->second / seconds / ranks;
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
    state.SkipWithError("run Cluster/<workload>/plain first (same filter)");
    return;
  }
  std::vector<double> t;
  double sum = 0;
  std::pair<double, std::string> longest{0, ""};
  for (const auto& u : it->second) t.push_back(u.first), sum += u.first, longest = std::max(longest, u);
  double m = 0;
  for (auto _ : state) benchmark::DoNotOptimize(m = makespan(t, ranks));
  state.counters["units"] = static_cast<double>(t.size());
  state.counters["work_s"] = sum;
  state.counters["makespan_s"] = m;
  state.counters["speedup_bound"] = sum / m;
  state.counters["longest_s"] = longest.first;
  state.SetLabel("longest unit: " + longest.second);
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
