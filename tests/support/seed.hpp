// The seed of a test run: STABGEOM_TEST_SEED if set, else a fixed default, so that a
// plain run is reproducible and a failing randomised case can be replayed.
#pragma once

#include <cstdint>
#include <cstdlib>
#include <string>

namespace stabgeom::test {

inline std::uint64_t seed() {
  static const std::uint64_t s = [] {
    const char* env = std::getenv("STABGEOM_TEST_SEED");
    return env ? std::stoull(env) : std::uint64_t{20261213};
  }();
  return s;
}

// The scale of the random iteration counts: STABGEOM_TEST_SCALE (0 < scale <= 1) if set,
// else 1. The sanitizer pass runs with 0.1 (tools/test.sh): the same checks on fewer
// random cases, where each costs ten times as much.
inline double scale() {
  static const double s = [] {
    const char* env = std::getenv("STABGEOM_TEST_SCALE");
    const double v = env ? std::strtod(env, nullptr) : 1.0;
    return v > 0 && v <= 1 ? v : 1.0;
  }();
  return s;
}

// n scaled, never below `least`.
inline int scaled(int n, int least = 1) {
  const int m = static_cast<int>(n * scale());
  return m < least ? least : m;
}

}  // namespace stabgeom::test
