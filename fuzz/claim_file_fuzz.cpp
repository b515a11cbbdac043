// libFuzzer target for the claim-file loader: any input must either load or be refused
// with a stabgeom::Error (bad-claim-file). Anything else (another exception, a crash, a
// sanitizer report) is a bug. Loaded claims are also evaluated once, at the lower ends of
// their ranges, which exercises the compiled expressions and the predicates, and their
// positivity certificate is sought (the exact expansion of the conclusion).
//   see fuzz/README.md for the build and the runs so far
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "geom/error.hpp"
#include "proofs/claim_file.hpp"
#include "proofs/hermite.hpp"
#include "proofs/positivity.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  stabgeom::proofs::FileClaim f;
  try {
    f = stabgeom::proofs::load_claim_text(text, "fuzz.toml");
  } catch (const stabgeom::Error&) {
    return 0;  // refused with a clear error: fine
  }
  // Bounded work only: claims with region predicates (they have no margin) build CGAL
  // arrangements, far too slow to fuzz. Every part of the first instances is evaluated
  // exactly and in floating point, at the lower ends of its ranges.
  std::size_t instances = 0;
  for (const auto& inst : f.instances) {
    if (++instances > 4) break;
    for (const auto& part : inst.parts) {
      if (!part.claim.margin) continue;
      stabgeom::proofs::Point p;
      std::vector<double> v;
      for (const auto& par : part.claim.parameters) p.values.push_back(par.lo), v.push_back(stabgeom::to_double(par.lo));
      try {
        (void)part.claim.evaluate(p);
      } catch (const stabgeom::Error&) {
      }
      (void)part.claim.margin(v);
      // The positivity certificate's exact expansion: found or not, never an exception.
      (void)stabgeom::proofs::positivity_certificate(part);
      // The Hermite certificate's: its Bezout matrix, minors and identities, the same.
      (void)stabgeom::proofs::hermite_certificate(part);
    }
  }
  return 0;
}
