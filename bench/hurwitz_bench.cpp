// ns per stability test, for every test, on one polynomial set per degree, beside the
// anchor (BM_Anchor: a yes/no double Routh) measured in the same run.
//   build/bench/hurwitz_bench --benchmark_min_time=0.5
// The set: 64 polynomials per degree, products of random real and complex-pair factors
// with rational roots, about half of them stable (fixed seed: the same set every run).
#include <benchmark/benchmark.h>

#include <map>
#include <random>
#include <utility>
#include <vector>

#include "geom/hurwitz.hpp"

namespace geom = stabgeom::geom;
using stabgeom::Q;

namespace {

struct Instance {
  geom::Polynomial exact;
  geom::IntervalView view;
  std::vector<double> floating;
};

std::vector<Instance> make_set(int degree) {
  std::mt19937_64 rng(1000 + static_cast<unsigned>(degree));
  auto uniform = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  // -> Q: gmpxx expressions must not outlive their operands (auto would dangle).
  auto positive = [&]() -> Q { return stabgeom::fraction(uniform(1, 64), uniform(1, 16)) / 8; };
  std::vector<Instance> set;
  for (int i = 0; i < 64; ++i) {
    const bool all_left = i % 2 == 0;  // half stable by construction
    geom::Polynomial p(std::vector<Q>{Q(1)});
    while (p.degree() < degree) {
      const int sign = (!all_left && uniform(0, 2) == 0) ? 1 : -1;  // +1: right half-plane
      if (degree - p.degree() >= 2 && uniform(0, 1) == 1) {
        const Q re = positive() * sign, im = positive();
        p = p * geom::Polynomial({re * re + im * im, -2 * re, Q(1)});
      } else {
        p = p * geom::Polynomial({-positive() * sign, Q(1)});
      }
    }
    if (!all_left && geom::count_roots_fraction_free(p).is_hurwitz()) {
      --i;  // it came out stable after all: draw again so that the split stays one half
      continue;
    }
    set.push_back({p, geom::IntervalView(p), p.to_doubles()});
  }
  return set;
}

const std::vector<Instance>& set_for(int degree) {
  static std::map<int, std::vector<Instance>> cache;
  auto it = cache.find(degree);
  if (it == cache.end()) it = cache.emplace(degree, make_set(degree)).first;
  return it->second;
}

template <class Test>
void run(benchmark::State& state, Test test) {
  const auto& set = set_for(static_cast<int>(state.range(0)));
  int stable = 0;
  for (auto _ : state)
    for (const Instance& x : set) {
      const bool s = test(x);
      benchmark::DoNotOptimize(s);
      stable += s;
    }
  state.counters["ns_per_test"] = benchmark::Counter(
      static_cast<double>(state.iterations() * set.size()),
      benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["stable_share"] =
      static_cast<double>(stable) / static_cast<double>(state.iterations() * set.size());
}

void BM_FractionFree(benchmark::State& s) {
  run(s, [](const Instance& x) { return geom::count_roots_fraction_free(x.exact).is_hurwitz(); });
}
void BM_Rational(benchmark::State& s) {
  run(s, [](const Instance& x) { return geom::count_roots_rational(x.exact).is_hurwitz(); });
}
// A certified test's runs, with the share of them that went exact: `test` answers
// {stable, exact_fallback}.
template <class Test>
void run_certified(benchmark::State& s, Test test) {
  int fallbacks = 0, tests = 0;
  run(s, [&](const Instance& x) {
    const auto [stable, fallback] = test(x);
    fallbacks += fallback;
    ++tests;
    return stable;
  });
  s.counters["fallback_share"] = static_cast<double>(fallbacks) / tests;
}
void BM_Certified(benchmark::State& s) {
  run_certified(s, [](const Instance& x) {
    const auto r = geom::count_roots_certified(x.exact, x.view);
    return std::pair{r.counts.is_hurwitz(), r.exact_fallback};
  });
}
// The same question as the anchor's: yes or no, certified (is_hurwitz_certified).
void BM_CertifiedYesNo(benchmark::State& s) {
  run_certified(s, [](const Instance& x) {
    const auto r = geom::is_hurwitz_certified(x.exact, x.view);
    return std::pair{r.hurwitz, r.exact_fallback};
  });
}
void BM_Floating(benchmark::State& s) {
  run(s, [](const Instance& x) { return geom::count_roots_floating(x.floating).is_hurwitz(); });
}
void BM_Eigen(benchmark::State& s) {
  run(s, [](const Instance& x) { return geom::count_roots_eigen(x.floating).is_hurwitz(); });
}

// The reference row (issue 18's anchor): a plain double Routh scheme that only answers
// yes or no, on the stack, stopping at the first first-column entry that is not
// positive. Not certified, not a root count: the floor a certified yes/no test is held to.
bool routh_yes_no(const std::vector<double>& a) {
  const int n = static_cast<int>(a.size()) - 1;
  if (a[n] <= 0) return false;
  double buf0[geom::kMaxFloatingDegree / 2 + 2], buf1[geom::kMaxFloatingDegree / 2 + 2];
  double* upper = buf0;
  double* lower = buf1;
  const int width = n / 2 + 1;
  for (int j = 0; j < width; ++j) {
    upper[j] = a[n - 2 * j];
    lower[j] = n - 2 * j - 1 >= 0 ? a[n - 2 * j - 1] : 0.0;
  }
  for (int row = 1; row <= n; ++row) {
    if (!(lower[0] > 0)) return false;
    const double q = upper[0] / lower[0];
    for (int j = 0; j + 1 < width; ++j) upper[j] = upper[j + 1] - q * lower[j + 1];
    upper[width - 1] = 0.0;
    std::swap(upper, lower);
  }
  return true;
}
void BM_Anchor(benchmark::State& s) {
  run(s, [](const Instance& x) { return routh_yes_no(x.floating); });
}

}  // namespace

#define STABGEOM_DEGREES ->Arg(4)->Arg(6)->Arg(10)->Arg(20)->Arg(30)->Arg(40)
BENCHMARK(BM_Anchor) STABGEOM_DEGREES;
BENCHMARK(BM_FractionFree) STABGEOM_DEGREES;
BENCHMARK(BM_Rational) STABGEOM_DEGREES;
BENCHMARK(BM_Certified) STABGEOM_DEGREES;
BENCHMARK(BM_CertifiedYesNo) STABGEOM_DEGREES;
BENCHMARK(BM_Floating) STABGEOM_DEGREES;
BENCHMARK(BM_Eigen) STABGEOM_DEGREES;
BENCHMARK_MAIN();
