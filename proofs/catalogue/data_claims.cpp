// The built-in claims stated as data (proofs/catalogue/*.toml): loaded by the claim files'
// own loader and registered like the others. A malformed data file is a build defect: the
// program stops at start-up, naming it.
#include <cstdlib>
#include <iostream>
#include <memory>

#include "geom/error.hpp"
#include "proofs/catalogue/data_files.hpp"
#include "proofs/claim_file.hpp"

namespace stabgeom::proofs::builtin::data_claims {
namespace {

void register_data_claims() {
  for (const DataFile& f : data_files()) {
    try {
      auto fc = std::make_shared<FileClaim>(
          load_claim_text(std::string(f.text), "proofs/catalogue/" + std::string(f.name), true));
      Claim c = fc->claim;
      c.parts = fc;
      register_claim(std::move(c));
    } catch (const Error& e) {
      std::cerr << "stabgeom: built-in data file proofs/catalogue/" << f.name << ": " << e.what() << '\n';
      std::abort();
    }
  }
}

const bool registered = register_loader(register_data_claims);

}  // namespace
}  // namespace stabgeom::proofs::builtin::data_claims
