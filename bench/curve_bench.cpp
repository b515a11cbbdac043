// Exact D-curve analysis per curve: the univariate part (cusps, tangents, inflections) and
// the self-intersections (bivariate), for the (a0, a1) plane of degree n.
//   build/bench/curve_bench --benchmark_min_time=0.5
// Each iteration perturbs a2 by k/1009 so that CGAL's caches do not answer for it.
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "bench/support/instances.hpp"
#include "geom/curve.hpp"
#include "geom/detail/homogeneous_sign.hpp"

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

// The sign of an integer polynomial at a rational, as CGAL's bisection asks for it, at the
// sizes profiled in `curve` at n = 24: (degree, bits of the coefficients, bits of the
// point's numerator; the denominator a power of two of as many bits) = (11, 366, 958),
// (55, 1931, 908), (275, 1909, 4), the calls that took the time. Reference row: Horner's rule in GMP's rationals, which
// is what CGAL's Polynomial<Gmpz>::sign_at(Gmpq) did.
struct SignCase {
  std::vector<stabgeom::Z> c;
  std::vector<mpz_srcptr> ptrs;
  stabgeom::Z a, b;
};

SignCase sign_case(int degree, int coefficient_bits, int point_bits) {
  std::mt19937_64 rng(static_cast<unsigned>(degree));
  auto random_bits = [&](int bits) {
    stabgeom::Z z = 1;
    for (int i = 1; i < bits; ++i) z = 2 * z + static_cast<int>(rng() & 1);
    return z;
  };
  SignCase s;
  for (int k = 0; k <= degree; ++k) s.c.push_back(rng() % 2 ? random_bits(coefficient_bits) : stabgeom::Z(-random_bits(coefficient_bits)));
  for (const auto& z : s.c) s.ptrs.push_back(z.get_mpz_t());
  s.a = random_bits(point_bits);
  mpz_ui_pow_ui(s.b.get_mpz_t(), 2, static_cast<unsigned long>(point_bits));
  return s;
}

SignCase sign_case(const benchmark::State& state) {
  return sign_case(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)), static_cast<int>(state.range(2)));
}

// The profiled sizes, and two more that show where Horner's rule wins: small points.
void sign_cases(benchmark::internal::Benchmark* b) {
  b->Args({11, 366, 958})->Args({55, 1931, 908})->Args({55, 1931, 300})->Args({55, 1931, 64})->Args({275, 1909, 4});
}

void BM_SignAtRational(benchmark::State& state) {
  const SignCase s = sign_case(state);
  const Q x(s.a, s.b);
  for (auto _ : state) {
    Q acc = 0;
    for (auto k = s.c.size(); k-- > 0;) acc = acc * x + Q(s.c[k]);
    benchmark::DoNotOptimize(sgn(acc));
  }
}

void BM_SignAtHorner(benchmark::State& state) {
  const SignCase s = sign_case(state);
  for (auto _ : state)
    benchmark::DoNotOptimize(geom::detail::homogeneous_sign_horner(s.ptrs.data(), s.ptrs.size(), s.a.get_mpz_t(), s.b.get_mpz_t()));
}

void BM_SignAtSplit(benchmark::State& state) {
  const SignCase s = sign_case(state);
  for (auto _ : state)
    benchmark::DoNotOptimize(geom::detail::homogeneous_sign_split(s.ptrs.data(), s.ptrs.size(), s.a.get_mpz_t(), s.b.get_mpz_t()));
}

// Refining one root by `bits` bits: bisection with an exact sign per step (what CGAL's
// refinement did, with the integer sign) against quadratic interval refinement
// (enclose_root). The polynomial: degree 55 with 1931-bit coefficients, c_k > 0 for k > 0
// and c_0 = -(c_1 + ... + c_d) - 1, so that its one positive root lies in (1, 2).
SignCase root_case() {
  SignCase s = sign_case(55, 1931, 1);
  stabgeom::Z sum = 0;
  for (std::size_t k = 1; k < s.c.size(); ++k) {
    s.c[k] = abs(s.c[k]);
    sum += s.c[k];
  }
  s.c[0] = -sum - 1;
  s.ptrs.clear();
  for (const auto& z : s.c) s.ptrs.push_back(z.get_mpz_t());
  return s;
}

void BM_RefineByBisection(benchmark::State& state) {
  const SignCase s = root_case();
  const auto bits = static_cast<int>(state.range(0));
  for (auto _ : state) {
    Q lo = 1, hi = 2;
    for (int i = 0; i < bits; ++i) {
      const Q m = (lo + hi) / 2;
      const int sg = geom::detail::homogeneous_sign(s.ptrs.data(), s.ptrs.size(), m.get_num_mpz_t(), m.get_den_mpz_t());
      (sg < 0 ? lo : hi) = m;
    }
    benchmark::DoNotOptimize(lo);
  }
}

void BM_RefineByEnclosure(benchmark::State& state) {
  const SignCase s = root_case();
  const auto bits = static_cast<unsigned long>(state.range(0));
  for (auto _ : state) {
    const auto r = geom::detail::enclose_root(s.ptrs.data(), s.ptrs.size(), Q(1), Q(2), -1, bits);
    benchmark::DoNotOptimize(r.lo);
  }
}

}  // namespace

BENCHMARK(BM_Evaluate)->Arg(6)->Arg(10)->Arg(20)->Arg(30)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_EvaluateRationalHorner)->Arg(6)->Arg(10)->Arg(20)->Arg(30)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_AnalyseCurve)->Arg(6)->Arg(10)->Arg(14)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SelfIntersections)->Arg(6)->Arg(10)->Arg(14)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SignAtRational)->Apply(sign_cases)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SignAtHorner)->Apply(sign_cases)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SignAtSplit)->Apply(sign_cases)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_RefineByBisection)->Arg(64)->Arg(900)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RefineByEnclosure)->Arg(64)->Arg(900)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
