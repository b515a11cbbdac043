// Seconds per proof: every part of the example claims and of the built-in data claims,
// each back-end and encoding on its own, side by side in one run (Z3's nlsat on both
// encodings, QEPCAD B on Lienard-Chipart; timeout 20 s each).
// Counters: `answer` (0 unsat, 1 sat, 2 bad model, 3 exists (QEPCAD B), 4 unknown,
// 5 unsupported) and `seconds` (the back-end's own time, QEPCAD B's with its input).
//   build/bench/prove_bench                      (all; a few minutes: timeouts cost 20 s)
//   build/bench/prove_bench --benchmark_filter=routh_hurwitz
// And the loader's cost of a declared [symmetry] (its exact check at every instance): the
// catalogue's Kuznetsov-Nikolaev form (n = 3 ... 8) loaded with its [symmetry] table and,
// the baseline in the same run, without it:
//   build/bench/prove_bench --benchmark_filter=Load
// And the positivity certificate (positivity.hpp) of Kuznetsov-Nikolaev's inequalities over the
// factor parameters at n = 5 and 10, against z3 on the same part within the effort that
// verify gives each encoding (rlimit 1 000 000, the baseline in the same run), and the
// Hermite certificate (hermite.hpp) against z3 at the catalogue's effort (rlimit 15 000 000):
//   build/bench/prove_bench --benchmark_filter=Certify
#include <benchmark/benchmark.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <string>
#include <vector>

#include "proofs/claim.hpp"
#include "proofs/claim_file.hpp"
#include "proofs/hermite.hpp"
#include "proofs/positivity.hpp"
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

void load(benchmark::State& state, const std::string& text) {
  for (auto _ : state) benchmark::DoNotOptimize(proofs::load_claim_text(text, "kn.toml", true));
}

void register_loads() {
  std::ifstream in(STABGEOM_CATALOGUE "/nik23_kuznetsov_nikolaev_fixed_degree.toml");
  const std::string with((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto at = with.find("[symmetry]");
  if (at == std::string::npos) return;
  const std::string without = with.substr(0, at) + with.substr(with.find('\n', with.find("map =", at)) + 1);
  benchmark::RegisterBenchmark("Load/kuznetsov-nikolaev.fixed-degree/without-symmetry", [without](benchmark::State& s) { load(s, without); })
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("Load/kuznetsov-nikolaev.fixed-degree/with-symmetry", [with](benchmark::State& s) { load(s, with); })
      ->Unit(benchmark::kMillisecond);
}

void register_certificates() {
  std::ifstream in(STABGEOM_CATALOGUE "/nik23_kuznetsov_nikolaev.toml");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (text.empty()) return;
  static const proofs::FileClaim factored = proofs::load_claim_text(text, "kn.toml", true);
  for (const auto& inst : factored.instances) {
    const long n = inst.families.front().second;
    if (n != 5 && n != 10) continue;
    const proofs::FileClaim::Part* part = &inst.parts.front();
    const std::string name = "Certify/kuznetsov-nikolaev/n=" + std::to_string(n);
    benchmark::RegisterBenchmark((name + "/positivity").c_str(), [part](benchmark::State& s) {
      for (auto _ : s) benchmark::DoNotOptimize(proofs::positivity_certificate(*part));
    })->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark((name + "/z3-rlimit-1000000").c_str(), [part](benchmark::State& s) {
      solve::Attempt a;
      for (auto _ : s) a = solve::prove_part(*part, solve::Encoding::lienard_chipart, kTimeout, 1000000);
      s.counters["answer"] = static_cast<double>(a.answer);
    })->Iterations(1)->UseRealTime()->Unit(benchmark::kMillisecond);
  }
  // The Hermite certificate, against z3 on the same part: of the Hermite-Biehler curve's rate
  // (n = 6: z3 proves it; n = 8: z3 leaves it undecided at the catalogue's effort), and of
  // Theorem 3.3's phase form, the roots of U and V among its conjuncts (n = 5: z3 proves its
  // scale-normalised form; n = 8: undecided), of Theorem 3.1's segment (the same degrees), and
  // of Lemma 3.2's necessity over P's root gaps.
  auto hermite_against_z3 = [](const char* file, const std::string& stem, std::vector<long> degrees) {
    std::ifstream file_in(std::string(STABGEOM_CATALOGUE "/") + file);
    const std::string claim((std::istreambuf_iterator<char>(file_in)), std::istreambuf_iterator<char>());
    if (claim.empty()) return;
    static std::vector<std::unique_ptr<proofs::FileClaim>> claims;  // the parts outlive the registration
    claims.push_back(std::make_unique<proofs::FileClaim>(proofs::load_claim_text(claim, file, true)));
    for (const auto& inst : claims.back()->instances) {
      const long n = inst.families.front().second;
      if (std::find(degrees.begin(), degrees.end(), n) == degrees.end()) continue;
      const proofs::FileClaim::Part* part = &inst.parts.front();
      const std::string name = "Certify/" + stem + "/n=" + std::to_string(n);
      benchmark::RegisterBenchmark((name + "/hermite").c_str(), [part](benchmark::State& s) {
        for (auto _ : s) benchmark::DoNotOptimize(proofs::hermite_certificate(*part));
      })->Unit(benchmark::kMillisecond);
      benchmark::RegisterBenchmark((name + "/z3-rlimit-15000000").c_str(), [part](benchmark::State& s) {
        solve::Attempt a;
        for (auto _ : s) a = solve::prove_part(*part, solve::Encoding::lienard_chipart, kTimeout, 15000000);
        s.counters["answer"] = static_cast<double>(a.answer);
      })->Iterations(1)->UseRealTime()->Unit(benchmark::kMillisecond);
    }
  };
  hermite_against_z3("nik23_hb_phase_monotone_fixed_degree.toml", "hb-phase.monotone", {6, 8});
  hermite_against_z3("nik23_thm3_3_phase_fixed_degree.toml", "thm3_3.phase", {5, 8});
  hermite_against_z3("nik23_thm3_1_fixed_degree.toml", "thm3_1", {5, 8});  // the segment
  // Over the root gaps: Lemma 3.2's necessity (n = 6: z3 proves it; n = 8: undecided).
  hermite_against_z3("nik23_lemma3_2_necessary_fixed_degree.toml", "lemma3_2", {6, 8});
}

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
  register_loads();
  register_certificates();
  for (const auto& f : g_files) register_claim(*f);
  for (const auto& c : proofs::catalogue())
    if (c.parts) register_claim(*c.parts);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  return 0;
}
