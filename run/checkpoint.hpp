// The checkpoint of a verify run (--checkpoint FILE): the options, and each finished
// claim's JSON, text, report data and digest. Written after every claim (atomically);
// read back to skip the claims already judged.
//
// Nothing stored is trusted as it stands: every entry this run would use is rebuilt and
// re-checked before anything is judged. Its digest (the claim's definition, the options,
// the result) must match, the verdict is rebuilt from the stored fields with every stored
// point re-evaluated exactly (a refutation's certificate must still be violated), and the
// rebuilt verdict must print as the stored JSON and text, byte for byte. Anything else is
// bad-checkpoint, naming the claim. A checkpoint never carries a proof: an entry that says
// "proved" anywhere is judged again. Every verdict taken from it is marked as resumed
// (Verdict::resumed_from). The trust model is docs/reliability.md's, "Checkpoints".
#pragma once

#include <map>
#include <string>
#include <vector>

#include "run/options.hpp"
#include "run/plan.hpp"

namespace stabgeom::run {

// The digest of an entry: SHA-256 of the claim's definition (claim_json and a claim file's
// whole text), the checkpoint's options, the stored JSON and the stored text followed by
// the report data's JSON. Public so that a test can forge an entry as an adversary would.
std::string entry_digest(const proofs::Claim& c, const Json& options, const Json& json, const std::string& text);

class Checkpoint {
 public:
  // A checkpoint at `path` for a run with `options`; nothing is read yet.
  Checkpoint(std::string path, const RunOptions& options);

  const std::string& path() const { return path_; }

  // Reads the file (a new path holds nothing) and rebuilds every entry of `items`, by
  // claim id. Throws Error (bad-checkpoint) on anything it cannot trust.
  std::map<std::string, Rebuilt> resume(const std::vector<Item>& items);

  // Records a finished claim (its Plan::entry) and rewrites the file atomically.
  void record(const proofs::Claim& claim, const Json& entry);

 private:
  [[noreturn]] void refuse(const std::string& reason) const;
  std::string path_;
  Json options_;
  Json done_ = Json::object();  // id -> {"json", "text", "report", "digest"}
};

}  // namespace stabgeom::run
