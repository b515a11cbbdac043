// Exact D-curve analysis per curve: the univariate part (cusps, tangents, inflections) and
// the self-intersections (bivariate), for the (a0, a1) plane of degree n.
//   build/bench/curve_bench --benchmark_min_time=0.5
// Each iteration perturbs a2 by k/1009 so that CGAL's caches do not answer for it.
#include <benchmark/benchmark.h>

#include <random>

#include "bench/support/instances.hpp"
#include "geom/curve.hpp"

namespace geom = stabgeom::geom;
using stabgeom::Q;

namespace {

geom::ParametricCurve binomial_curve(int n, long variant) {
  return geom::as_parametric(geom::decompose(stabgeom::bench::binomial_plane(n, variant)));
}

void BM_AnalyseCurve(benchmark::State& state) {
  for (auto _ : state) {
    const auto a = geom::analyse_curve(binomial_curve(static_cast<int>(state.range(0)), stabgeom::bench::next_variant()));
    benchmark::DoNotOptimize(a.inflections.size());
  }
}

void BM_SelfIntersections(benchmark::State& state) {
  std::size_t found = 0;
  for (auto _ : state) {
    const auto s = geom::find_self_intersections(binomial_curve(static_cast<int>(state.range(0)), stabgeom::bench::next_variant()));
    found = s.points.size();
    benchmark::DoNotOptimize(found);
  }
  state.counters["self_intersections"] = static_cast<double>(found);
}

// Polynomial::evaluate (Horner's rule in integers, one reduction) against the reference
// row, Horner's rule in GMP's rationals (a reduction per operation), on the D-curve's
// coordinate numerators at the kind of points the pipeline evaluates them at: dyadic
// rationals of 20 to 60 bits (midpoints of isolating intervals) and 30-bit fractions.
std::vector<Q> evaluation_points() {
  std::mt19937_64 rng(20261222);
  std::vector<Q> pts;
  for (int i = 0; i < 64; ++i) {
    Q q(static_cast<long>(rng() % (1ul << 40)));
    q /= stabgeom::Z(1) << static_cast<unsigned>(20 + rng() % 41);
    pts.push_back(q);
  }
  for (int i = 0; i < 64; ++i) {
    Q q(static_cast<long>(rng() % (1ul << 30)), static_cast<long>(rng() % (1ul << 30) + 1));
    q.canonicalize();
    pts.push_back(q);
  }
  return pts;
}

template <bool Reference>
void evaluate_curve(benchmark::State& state) {
  const geom::ParametricCurve c = binomial_curve(static_cast<int>(state.range(0)), 0);
  const std::vector<Q> pts = evaluation_points();
  for (auto _ : state) {
    for (const Q& t : pts) {
      for (const geom::Polynomial* p : {&c.nx, &c.ny, &c.d}) {
        if constexpr (Reference) {
          Q acc = 0;
          for (int k = p->degree(); k >= 0; --k) acc = acc * t + (*p)[k];
          benchmark::DoNotOptimize(acc);
        } else {
          benchmark::DoNotOptimize(p->evaluate(t));
        }
      }
    }
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * static_cast<std::int64_t>(3 * pts.size()));
}

void BM_Evaluate(benchmark::State& state) { evaluate_curve<false>(state); }
void BM_EvaluateRationalHorner(benchmark::State& state) { evaluate_curve<true>(state); }

}  // namespace

BENCHMARK(BM_Evaluate)->Arg(6)->Arg(10)->Arg(20)->Arg(30)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_EvaluateRationalHorner)->Arg(6)->Arg(10)->Arg(20)->Arg(30)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_AnalyseCurve)->Arg(6)->Arg(10)->Arg(14)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SelfIntersections)->Arg(6)->Arg(10)->Arg(14)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
