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

}  // namespace stabgeom::test
