// Benchmark instances shared by the bench programs.
#pragma once

#include <vector>

#include "geom/section.hpp"

namespace stabgeom::bench {

// The (a0, a1) plane of degree n with a2..an from (s + 1)^n, a2 perturbed by
// (v mod 100003) / 100003 for variant v: every iteration meets new curves, because CGAL's
// curve kernel caches its analyses and a repeated curve would measure only the cache. (a0, a1) = (1, n) is stable
// for variant 0, so the region is non-empty.
// A fresh variant for every call in the process: benchmark repetitions restart their loops,
// and a counter local to the loop would meet the cached curves of the first repetition.
inline long next_variant() {
  static long v = 0;
  return ++v;
}

inline geom::Section binomial_plane(int n, long variant = 0) {
  std::vector<Q> c;
  Q b = 1;
  for (int k = 0; k <= n; ++k) {
    c.push_back(b);
    b = b * (n - k) / (k + 1);
  }
  c[2] += fraction(variant % 100003, 100003);  // distinct for 10^5 variants, in [0, 1)
  return geom::Section::coefficient_plane(c, 0, 1);
}

}  // namespace stabgeom::bench
