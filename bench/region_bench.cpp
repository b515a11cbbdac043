// The exact region and the exact D-curve sampling.
//   build/bench/region_bench --benchmark_min_time=0.5
// Instances: the (a0, a1) plane with a2..an of (s + 1)^n, for n = 6 and 10 (non-empty:
// (a0, a1) = (1, n) is stable there, also for every Γ of BM_GammaTopology: all roots at -1).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <random>
#include <vector>

#include "geom/region.hpp"
#include "geom/region_geometry.hpp"
#include "geom/section.hpp"
#include "bench/support/instances.hpp"

namespace geom = stabgeom::geom;
using stabgeom::Q;

namespace {

using stabgeom::bench::binomial_plane;

void BM_ExactTopology(benchmark::State& state) {
  int components = 0;
  for (auto _ : state) {
    const auto t = geom::region_topology(binomial_plane(static_cast<int>(state.range(0)), stabgeom::bench::next_variant()));
    components = t.components;
    benchmark::DoNotOptimize(components);
  }
  state.counters["components"] = components;
}

// Membership of 1000 random rational points in the box around the region, by vertical
// slabs (method 0, contains) or by CGAL's batched sweep (method 1, contains_by_sweep). Each
// iteration queries a fresh variant's region, built untimed: CGAL caches its analyses of
// curves and of curve pairs across calls, and one region queried again and again measures
// those caches (the sweep's time falls by a factor of four within a few iterations), not a
// query made once after building the region, as the tests and `region` make it.
void BM_Contains(benchmark::State& state) {
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(-0.1, 1.1);
  const bool sweep = state.range(1) == 1;
  int inside = 0;
  for (auto _ : state) {
    state.PauseTiming();
    const geom::ExactRegion region(binomial_plane(static_cast<int>(state.range(0)), stabgeom::bench::next_variant()));
    const auto box = region.exact_box();
    const double x0 = box->k1_inf.value, x1 = box->k1_sup.value, y0 = box->k2_inf.value, y1 = box->k2_sup.value;
    std::vector<geom::PointQ> pts;
    for (int i = 0; i < 1000; ++i) pts.push_back({Q(x0 + u(rng) * (x1 - x0)), Q(y0 + u(rng) * (y1 - y0))});
    state.ResumeTiming();
    const std::vector<bool> in = sweep ? region.contains_by_sweep(pts) : region.contains(pts);
    inside = static_cast<int>(std::count(in.begin(), in.end(), true));
    benchmark::DoNotOptimize(inside);
  }
  state.SetLabel(sweep ? "sweep" : "slabs");
  state.counters["inside"] = inside;
}

void BM_SampleDCurve(benchmark::State& state) {
  const geom::Section s = binomial_plane(10);
  const auto dd = geom::decompose(s);
  geom::SamplingOptions o;
  o.max_points = static_cast<int>(state.range(0));
  o.tolerance = 1e-12;  // never satisfied: the budget decides the count
  std::size_t points = 0;
  for (auto _ : state) {
    points = 0;
    for (const auto& b : geom::sample_dcurve(dd, o)) points += b.points.size();
    benchmark::DoNotOptimize(points);
  }
  state.counters["points"] = static_cast<double>(points);
  state.counters["ns_per_point"] = benchmark::Counter(static_cast<double>(points) * static_cast<double>(state.iterations()),
                                                      benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

// The boundary structure on top of a built region: breakpoints, one located point per
// D-curve piece, the boundary walks.
void BM_BoundaryStructure(benchmark::State& state) {
  const geom::ExactRegion region(binomial_plane(static_cast<int>(state.range(0))));
  std::size_t pieces = 0;
  for (auto _ : state) {
    const auto b = region.boundary();
    pieces = b.pieces.size();
    benchmark::DoNotOptimize(pieces);
  }
  state.counters["pieces"] = static_cast<double>(pieces);
}

// Exact convexity from the boundary structure (arcs and corners).
void BM_ExactConvexity(benchmark::State& state) {
  const geom::ExactRegion region(binomial_plane(static_cast<int>(state.range(0))));
  const auto b = region.boundary();
  int corners = 0;
  for (auto _ : state) {
    const auto v = geom::decide_convexity(region.section(), region.decomposition(), region.topology(), b);
    corners = v.corners;
    benchmark::DoNotOptimize(corners);
  }
  state.counters["corners"] = corners;
}

// The polygonal region with about range(1) vertices, and its exact area.
void BM_PolygonalRegion(benchmark::State& state) {
  const geom::ExactRegion region(binomial_plane(static_cast<int>(state.range(0))));
  const auto b = region.boundary();
  const geom::PolygonOptions o{static_cast<int>(state.range(1))};
  std::size_t vertices = 0;
  for (auto _ : state) {
    const auto polys = geom::polygonal_region(region.decomposition(), b, o);
    vertices = 0;
    for (const auto& loop : polys.at(0)->loops) vertices += loop.size();
    benchmark::DoNotOptimize(vertices);
  }
  state.counters["vertices"] = static_cast<double>(vertices);
  state.counters["ns_per_vertex"] =
      benchmark::Counter(static_cast<double>(vertices) * static_cast<double>(state.iterations()),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

// The exact topology along each contour Γ, side by side with the Hurwitz case (range(1) = 0).
const char* const kGammas[] = {"hurwitz", "shift:1/2", "sector:2", "disc:-1,1/2"};

void BM_GammaTopology(benchmark::State& state) {
  const geom::Gamma gamma = geom::parse_gamma(kGammas[state.range(1)], "bench");
  int components = 0;
  for (auto _ : state) {
    geom::Section s = binomial_plane(static_cast<int>(state.range(0)), stabgeom::bench::next_variant());
    s.gamma = gamma;
    const auto t = geom::region_topology(s);
    components = t.components;
    benchmark::DoNotOptimize(components);
  }
  state.SetLabel(gamma.spec());
  state.counters["components"] = components;
}

}  // namespace

BENCHMARK(BM_GammaTopology)
    ->ArgsProduct({{6, 10}, {0, 1, 2, 3}})
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BoundaryStructure)->Arg(6)->Arg(10)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ExactConvexity)->Arg(6)->Arg(10)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PolygonalRegion)
    ->Args({6, 100})->Args({6, 1000})->Args({6, 10000})->Args({6, 100000})->Args({10, 10000})
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ExactTopology)->Arg(6)->Arg(10)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Contains)->ArgsProduct({{6, 10}, {0, 1}})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SampleDCurve)->Arg(100)->Arg(1000)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
