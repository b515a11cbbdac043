// The built-in claims stated as data (proofs/catalogue/*.toml): loaded by the claim files'
// own loader and registered like the others. A malformed data file is a build defect: the
// program stops at start-up, naming it.
#include <cstdlib>
#include <functional>
#include <iostream>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "geom/error.hpp"
#include "proofs/catalogue/data_files.hpp"
#include "proofs/claim_file.hpp"

namespace stabgeom::proofs::builtin::data_claims {
namespace {

[[noreturn]] void defect(std::string_view file, const std::string& what) {
  std::cerr << "stabgeom: built-in data file proofs/catalogue/" << file << ": " << what << '\n';
  std::abort();
}

// Each data file's uses = [...] names another data file's id, and no chain of them returns to
// where it started.
void check_uses(const std::vector<std::pair<std::string_view, std::shared_ptr<FileClaim>>>& loaded) {
  std::map<std::string, const FileClaim*> by_id;
  for (const auto& [name, fc] : loaded) by_id[fc->claim.id] = fc.get();
  for (const auto& entry : loaded) {
    const std::string_view file = entry.first;
    const FileClaim& self = *entry.second;
    for (const auto& id : self.uses)
      if (!by_id.count(id)) defect(file, "uses " + id + ", which is no built-in claim stated in the claim language");
    std::set<std::string> seen;
    std::function<void(const FileClaim&)> walk = [&](const FileClaim& f) {
      for (const auto& id : f.uses) {
        if (id == self.claim.id) defect(file, "its uses return to it (through " + f.claim.id + ")");
        if (seen.insert(id).second) walk(*by_id.at(id));
      }
    };
    walk(self);
  }
}

void register_data_claims() {
  std::vector<std::pair<std::string_view, std::shared_ptr<FileClaim>>> loaded;
  for (const DataFile& f : data_files()) {
    try {
      loaded.emplace_back(f.name, std::make_shared<FileClaim>(
                                      load_claim_text(std::string(f.text), "proofs/catalogue/" + std::string(f.name), true)));
    } catch (const Error& e) {
      defect(f.name, e.what());
    }
  }
  check_uses(loaded);
  for (auto& [name, fc] : loaded) {
    Claim c = fc->claim;
    c.parts = fc;
    register_claim(std::move(c));
  }
}

const bool registered = register_loader(register_data_claims);

}  // namespace
}  // namespace stabgeom::proofs::builtin::data_claims
