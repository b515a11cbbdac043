#include "run/checkpoint.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>

#include <sys/stat.h>

#include "geom/error.hpp"
#include "proofs/digest.hpp"
#include "reports/output.hpp"
#include "reports/text.hpp"

namespace stabgeom::run {
namespace {

Json options_json(const RunOptions& o) {
  Json j{{"seed", o.seed}, {"budget", o.budget}, {"method", std::string(proofs::to_string(o.method))}};
  // (each absent where it does not apply, so that a checkpoint names what it was made with)
  if (o.proving == RunOptions::Proving::full) j["prove"] = true, j["timeout"] = o.prover.timeout;
  if (o.proving != RunOptions::Proving::none) j["prove_effort"] = o.prover.rlimit;
  return j;
}

}  // namespace

// SHA-256 of what an entry binds: the claim's definition (a claim file's whole text, its
// [polynomials] and [let] too), the options and the stored result. It catches damage and
// edits that do not recompute it; it is no signature (docs/reliability.md, "Checkpoints").
std::string entry_digest(const proofs::Claim& c, const Json& options, const Json& json, const std::string& text) {
  return proofs::sha256_digest(proofs::claim_json(c).dump() + '\n' + c.definition + '\n' + options.dump() + '\n' +
                               json.dump() + '\n' + text);
}

namespace {

// Whether a verdict says "proved" anywhere (itself, a part, a degree): a checkpoint never
// carries a proof, so such a claim is judged again (its proofs redone, or read from the
// store by their solver inputs' digests).
bool says_proved(const proofs::Verdict& v) {
  if (v.strength == proofs::Strength::proved) return true;
  for (const auto& p : v.parts)
    if (p.strength == proofs::Strength::proved) return true;
  for (const auto& d : v.degrees)
    if (d.strength == proofs::Strength::proved) return true;
  return false;
}

}  // namespace

Checkpoint::Checkpoint(std::string path, const RunOptions& options) : path_(std::move(path)), options_(options_json(options)) {}

void Checkpoint::refuse(const std::string& reason) const {
  fail("bad-checkpoint", "--checkpoint", path_, reason, "a file written by stabgeom verify --checkpoint, or a new path");
}

std::map<std::string, Rebuilt> Checkpoint::resume(const std::vector<Item>& items) {
  struct stat st;
  if (::stat(path_.c_str(), &st) != 0) {
    if (errno == ENOENT) return {};  // a new path
    refuse(std::string("the file cannot be read: ") + std::strerror(errno));
  }
  std::string content;
  if (!S_ISREG(st.st_mode)) refuse("it exists and is not a regular file; it is not overwritten");
  if (!reports::read_file(path_, content)) refuse("it exists but cannot be read; it is not overwritten");
  Json j;
  try {
    j = Json::parse(content);
  } catch (const nlohmann::json::exception& e) {
    refuse(std::string("the file is not a checkpoint: ") + e.what());
  }
  if (!j.is_object() || !j.contains("options") || !j.contains("done") || !j["done"].is_object())
    refuse("the file is not a checkpoint");
  if (j["options"] != options_)
    fail("bad-checkpoint", "--checkpoint", path_, "the checkpoint was written with other options (" + j["options"].dump() + ")",
         "the same --seed, --budget and --method, or a new path");
  for (const auto& [id, e] : j["done"].items()) {
    const bool shaped = e.is_object() && e.contains("json") && e["json"].is_object() && e.contains("text") &&
                        e["text"].is_string() && e.contains("digest") && e["digest"].is_string() &&
                        e["json"].contains("id") && e["json"]["id"] == id && e["json"].contains("verdict") &&
                        e["json"]["verdict"].is_string();
    if (!shaped) refuse("the entry of " + id + " is malformed (a missing, null or mistyped field)");
  }
  done_ = j["done"];

  std::map<std::string, Rebuilt> out;
  for (const Item& item : items) {
    const std::string& id = item.claim->id;
    if (!done_.contains(id)) continue;
    const Json& e = done_[id];
    const Json data = e.contains("report") ? e["report"] : Json();
    if (!data.is_object()) refuse("the entry of " + id + " is malformed (no report data)");
    if (e["digest"] != entry_digest(*item.claim, options_, e["json"], e["text"].get<std::string>() + data.dump()))
      refuse("the entry of " + id + " does not match its digest: it was edited, or written for another definition of the claim");
    try {
      Rebuilt r = rebuild(item, e["json"], data);
      if (r.verdict.verdict == proofs::Outcome::refuted &&
          !(r.verdict.certificate && r.verdict.certificate->evaluation.violated()))
        refuse("the certificate of " + id + " does not refute the claim when re-checked exactly");
      if (proofs::to_json(*r.claim, r.verdict) != e["json"] || reports::verdict_text(*r.claim, r.verdict) != e["text"])
        refuse("the entry of " + id + " does not rebuild into the verdict it stores");
      if (says_proved(r.verdict)) continue;  // judged again: a proof is redone, not read back
      r.verdict.resumed_from = path_;
      out.emplace(id, std::move(r));
    } catch (const proofs::MalformedJson& x) {
      refuse("the entry of " + id + " is malformed (" + x.what() + ")");
    } catch (const nlohmann::json::exception& x) {
      refuse("the entry of " + id + " is malformed (" + x.what() + ")");
    } catch (const Error& x) {
      if (x.id() == "bad-checkpoint") throw;
      refuse("the entry of " + id + " holds a point that is not the claim's (" + x.what() + ")");
    }
  }
  return out;
}

void Checkpoint::record(const proofs::Claim& claim, const Json& e) {
  done_[claim.id] = {{"json", e["json"]},
                     {"text", e["text"]},
                     {"report", e["report"]},
                     {"digest", entry_digest(claim, options_, e["json"], e["text"].get<std::string>() + e["report"].dump())}};
  reports::write_file_atomically(path_, Json{{"options", options_}, {"done", done_}}.dump(1) + "\n", "--checkpoint");
}

}  // namespace stabgeom::run
