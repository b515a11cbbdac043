// Exact D-curve analysis per curve: the univariate part (cusps, tangents, inflections) and
// the self-intersections (bivariate), for the (a0, a1) plane of degree n.
//   build/bench/curve_bench --benchmark_min_time=0.5
// Each iteration perturbs a2 by k/1009 so that CGAL's caches do not answer for it.
#include <benchmark/benchmark.h>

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

}  // namespace

BENCHMARK(BM_AnalyseCurve)->Arg(6)->Arg(10)->Arg(14)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SelfIntersections)->Arg(6)->Arg(10)->Arg(14)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
