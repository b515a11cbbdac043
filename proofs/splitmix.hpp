// splitmix64: small, fast, and the same on every platform (unlike the distributions of
// <random>, whose algorithms the standard leaves open). The random baseline of verify and
// the hypothesis samplers draw from it, so that a seed gives the same points everywhere.
#pragma once

#include <cstdint>

namespace stabgeom::proofs {

struct SplitMix {
  std::uint64_t state;
  std::uint64_t next() {
    std::uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }  // [0, 1)
};

}  // namespace stabgeom::proofs
