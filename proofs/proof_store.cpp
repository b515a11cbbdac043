#include "proofs/proof_store.hpp"

#include <sys/stat.h>

#include <fstream>
#include <map>
#include <sstream>

#include "geom/error.hpp"
#include "proofs/digest.hpp"
#include "proofs/recheck.hpp"
#include "proofs/solve.hpp"

namespace stabgeom::proofs {
namespace {

constexpr const char* kSchema = "stabgeom-proof-store/1";

bool regular_file(const std::string& path) {
  struct stat st;
  return ::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}

std::string read_all(const std::string& path, bool& ok) {
  std::ifstream in(path, std::ios::binary);
  ok = static_cast<bool>(in);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string named(const StoredProof& p) { return p.claim + (p.part.empty() ? "" : " (" + p.part + ")"); }

}  // namespace

Json to_json(const StoredProof& p) {
  Json j{{"claim", p.claim},     {"part", p.part},     {"answer", p.answer}, {"format", p.format},
         {"encoding", p.encoding}, {"backend", p.backend}, {"digest", p.digest}, {"file", p.file},
         {"seconds", p.seconds},   {"agreed_by", p.agreed}};
  if (p.rlimit > 0) j["rlimit"] = p.rlimit;
  if (p.timeout > 0) j["timeout"] = p.timeout;
  if (p.format == "qepcad") j["qepcad_cells"] = p.qepcad_cells;
  return j;
}

StoredProof stored_proof_from_json(const Json& j) {
  StoredProof p;
  p.claim = j.at("claim").get<std::string>();
  p.part = j.at("part").get<std::string>();
  p.answer = j.value("answer", std::string("unsat"));
  p.rlimit = j.value("rlimit", 0L);
  p.timeout = j.value("timeout", 0.0);
  p.format = j.at("format").get<std::string>();
  p.encoding = j.at("encoding").get<std::string>();
  p.backend = j.at("backend").get<std::string>();
  p.digest = j.at("digest").get<std::string>();
  p.file = j.at("file").get<std::string>();
  p.seconds = j.at("seconds").get<double>();
  p.agreed = j.at("agreed_by").get<std::vector<std::string>>();
  p.qepcad_cells = j.value("qepcad_cells", 0L);
  if (p.format != "smt2" && p.format != "qepcad") throw MalformedJson("no such solver input format \"" + p.format + "\"");
  if (p.answer != "unsat" && !(p.answer == "unknown" && p.format == "smt2" && (p.rlimit > 0 || p.timeout > 0)))
    throw MalformedJson("an answer that is neither a proof nor z3 undecided within a stated effort: \"" + p.answer + "\"");
  if (!solve::encoding_named(p.encoding)) throw MalformedJson("no such encoding \"" + p.encoding + "\"");
  if (p.digest.rfind("sha256:", 0) != 0) throw MalformedJson("a digest that is not sha256");
  if (p.file.empty() || p.file.find("..") != std::string::npos || p.file.front() == '/')
    throw MalformedJson("a file outside the store: \"" + p.file + "\"");
  return p;
}

std::string solver_input(const FileClaim::Part& part, const std::string& format, const std::string& encoding, std::string& why) {
  const auto e = solve::encoding_named(encoding);
  if (!e) {
    why = "no such encoding " + encoding;
    return {};
  }
  if (format == "qepcad") return solve::qepcad_input(part, why);
  return solve::smt2_input(part, *e, why);
}

ProofStore ProofStore::load(const std::string& dir, const std::string& shown, const std::string& option) {
  ProofStore s;
  s.shown_ = shown;
  const std::string index = dir + "/store.json";
  bool ok = false;
  const std::string text = regular_file(index) ? read_all(index, ok) : std::string();
  if (!ok) fail("bad-store", option, dir, "no proof store here (store.json is missing or unreadable)", "a directory written by stabgeom prove --out");
  Json j;
  try {
    j = Json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    fail("bad-store", option, dir, std::string("store.json is not JSON: ") + e.what(), "a directory written by stabgeom prove --out");
  }
  if (!j.is_object() || j.value("schema", std::string()) != kSchema || !j.contains("proofs") || !j["proofs"].is_array())
    fail("bad-store", option, dir, "store.json is not a proof store", std::string("a ") + kSchema + " index");
  for (std::size_t k = 0; k < j["proofs"].size(); ++k) {
    const Json& e = j["proofs"][k];
    try {
      StoredProof p = stored_proof_from_json(e);
      if (!regular_file(dir + "/" + p.file)) {
        s.problems_.push_back(named(p) + ": its input " + s.path_of(p) + " is missing");
        continue;
      }
      s.proofs_.push_back(std::move(p));
    } catch (const std::exception& x) {  // MalformedJson or a missing or mistyped field
      const bool has_claim = e.is_object() && e.contains("claim") && e["claim"].is_string();
      const bool has_part = has_claim && e.contains("part") && e["part"].is_string() && !e["part"].get<std::string>().empty();
      const std::string who = !has_claim ? "entry " + std::to_string(k + 1)
                              : e["claim"].get<std::string>() + (has_part ? " (" + e["part"].get<std::string>() + ")" : "");
      s.problems_.push_back(who + ": a malformed store entry (" + x.what() + ")");
    }
  }
  return s;
}

ProofStore::Found ProofStore::lookup(const FileClaim::Part& part) const {
  Found f;
  std::map<std::string, std::pair<long, double>> undecided;  // by encoding: the rlimit and the seconds spent on the input now
  for (const StoredProof& p : proofs_) {
    if (p.claim != part.claim.id || p.part != part.label) continue;
    std::string why;
    const std::string input = solver_input(part, p.format, p.encoding, why);
    if (input.empty()) {
      f.status = Found::Status::stale;
      f.note = "the stored entry " + path_of(p) + " is stale: the part has no " + p.encoding + " input now (" + why + ")";
      continue;
    }
    if (sha256_digest(input) != p.digest) {
      f.status = Found::Status::stale;
      f.note = "the stored entry " + path_of(p) + " is stale: the part's " + p.encoding + " input has changed since";
      continue;
    }
    if (p.answer == "unsat") return {Found::Status::proved, &p, "", 0};
    auto& [effort, seconds] = undecided[p.encoding];
    effort = std::max(effort, p.rlimit), seconds = std::max(seconds, p.timeout);
  }
  if (undecided.size() == 2) {  // both z3 encodings, each on the input now
    const auto& a = undecided.begin()->second;
    const auto& b = undecided.rbegin()->second;
    f = {Found::Status::undecided, nullptr, "", std::min(a.first, b.first), std::min(a.second, b.second)};
    return f;
  }
  for (const std::string& problem : problems_)
    if (f.status == Found::Status::none && problem.rfind(part.claim.id + (part.label.empty() ? ":" : " (" + part.label + "):"), 0) == 0)
      f.status = Found::Status::broken, f.note = problem;
  return f;
}

std::string ProofStore::rerun(const StoredProof& p) const {
  const std::string file = recheck::shell_word(path_of(p));
  if (p.format == "qepcad") return solve::qepcad_command(file, p.qepcad_cells);
  return "z3 " + file;
}

std::string store_index(const std::vector<StoredProof>& proofs) {
  auto a = Json::array();
  for (const StoredProof& p : proofs) a.push_back(to_json(p));
  return Json{{"schema", kSchema}, {"proofs", a}}.dump(1) + "\n";
}

}  // namespace stabgeom::proofs
