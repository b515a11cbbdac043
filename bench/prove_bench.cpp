// Seconds per proof: every part of the example claims and of the built-in data claims,
// each back-end and encoding on its own, side by side in one run (Z3's nlsat on both
// encodings, QEPCAD B on Lienard-Chipart; timeout 20 s each).
// Counters: `answer` (0 unsat, 1 sat, 2 bad model, 3 exists (QEPCAD B), 4 unknown,
// 5 unsupported) and `seconds` (the back-end's own time, QEPCAD B's with its input).
//   build/bench/prove_bench                      (all; a few minutes: timeouts cost 20 s)
//   build/bench/prove_bench --benchmark_filter=routh_hurwitz
#include <benchmark/benchmark.h>

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "proofs/claim.hpp"
#include "proofs/claim_file.hpp"
#include "proofs/solve.hpp"

namespace proofs = stabgeom::proofs;
namespace solve = stabgeom::proofs::solve;

namespace {

constexpr double kTimeout = 20;

void prove(benchmark::State& state, const proofs::FileClaim::Part* part, solve::Encoding e) {
  solve::Attempt a;
  for (auto _ : state) a = solve::prove_part(*part, e, kTimeout);
  state.counters["answer"] = static_cast<double>(a.answer);
  state.counters["seconds"] = a.seconds;
}

void qepcad(benchmark::State& state, const proofs::FileClaim::Part* part) {
  solve::Attempt a;
  for (auto _ : state) a = solve::qepcad_part(*part, kTimeout);
  state.counters["answer"] = static_cast<double>(a.answer);
  state.counters["seconds"] = a.seconds;
}

std::vector<std::shared_ptr<proofs::FileClaim>> g_files;  // the benchmarks point into these

void register_claim(const proofs::FileClaim& f) {
  for (const auto& inst : f.instances)
    for (const auto& part : inst.parts) {
      std::string label = part.label.empty() ? "all" : part.label;
      for (char& c : label)
        if (c == ' ') c = '_';
      for (const auto e : {solve::Encoding::lienard_chipart, solve::Encoding::routh})
        benchmark::RegisterBenchmark(("Prove/" + f.claim.id + "/" + label + "/z3/" + std::string(solve::to_string(e))).c_str(),
                                     [p = &part, e](benchmark::State& s) { prove(s, p, e); })
            ->Iterations(1)
            ->UseRealTime()
            ->Unit(benchmark::kMillisecond);
      benchmark::RegisterBenchmark(("Prove/" + f.claim.id + "/" + label + "/qepcad/lienard-chipart").c_str(),
                                   [p = &part](benchmark::State& s) { qepcad(s, p); })
          ->Iterations(1)
          ->UseRealTime()
          ->Unit(benchmark::kMillisecond);
    }
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> paths;
  for (const auto& e : std::filesystem::directory_iterator(STABGEOM_EXAMPLES))
    if (e.path().extension() == ".toml") paths.push_back(e.path().string());
  std::sort(paths.begin(), paths.end());
  for (auto& f : proofs::load_claim_files(paths)) g_files.push_back(std::make_shared<proofs::FileClaim>(std::move(f)));
  for (const auto& f : g_files) register_claim(*f);
  for (const auto& c : proofs::catalogue())
    if (c.parts) register_claim(*c.parts);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  return 0;
}
