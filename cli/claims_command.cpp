// stabgeom list [--json]
// stabgeom check CLAIM --params name=value,... [--expect holds|violated] [--json]
// stabgeom check FILE... [--seed S] [--budget N] [--json]          (claim files)
// stabgeom verify CLAIM... | --all [--seed S] [--budget N] [--out DIR] [--json]
// stabgeom prove CLAIM|FILE... | --all [--timeout S] [--backend z3|qepcad|all] [--json] [--out DIR]
#include <boost/uuid/detail/sha1.hpp>
#include <nlohmann/json.hpp>

#include <ostream>

#include "cli/cluster.hpp"
#include "cli/command_lines.hpp"
#include "cli/commands.hpp"
#include "cli/files.hpp"
#include "geom/error.hpp"
#include "geom/rational.hpp"
#include "proofs/claim.hpp"
#include "proofs/claim_file.hpp"
#include "proofs/prove.hpp"
#include "proofs/search.hpp"
#include "proofs/verify.hpp"
#include "reports/claim_json.hpp"
#include "reports/output.hpp"
#include "reports/report.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cerrno>
#include <cstring>
#include <ctime>
#include <map>
#include <numeric>
#include <optional>
#include <csignal>

#include <sys/stat.h>

namespace stabgeom::cli {
namespace {

using nlohmann::ordered_json;
using reports::claim_json;
using reports::evaluation_json;
using reports::verdict_json;

// Budgets beyond this are refused: each point costs up to tens of milliseconds.
constexpr long kMaxBudget = 1000000;

void check_budget(long budget) {
  if (budget < 1 || budget > kMaxBudget)
    fail("bad-usage", "--budget", std::to_string(budget), "out of range", "1 <= N <= " + std::to_string(kMaxBudget));
}

const proofs::Claim& claim_named(const std::string& id, const std::string& place) {
  if (const proofs::Claim* c = proofs::find_claim(id)) return *c;
  fail("unknown-claim", place, id, "no such claim in the catalogue", "an id from `stabgeom list`");
}

struct ListOptions {
  bool json = false;
};

struct CheckOptions {
  std::vector<std::string> targets;  // a built-in claim id (with --params) or claim files
  std::string id, params;
  std::uint64_t seed = 1;
  long budget = 200;
  int threads = 0;
  std::string expect;  // "", "holds" or "violated": the exit code says whether it matched
  bool json = false;
};

struct VerifyOptions {
  std::vector<std::string> ids;
  bool all = false, json = false;
  std::uint64_t seed = 1;
  long budget = 200;
  std::string method = "search";
  int threads = 0;
  double seconds = 0;
  std::string checkpoint;
  std::string out;  // report directory
  bool out_given = false;  // --out was given (an empty one is refused, not ignored)
  std::vector<std::string> claim_files;  // --claims
  bool prove = false;  // --prove: claims in the claim language go to the decision procedure
  double timeout = 20;
};

// What verify and prove judge: a claim, and the file (or data claim) whose parts it has.
struct Item {
  const proofs::Claim* claim;
  const proofs::FileClaim* file;
};

// The checkpoint of a verify run: the options, and each finished claim's JSON, text and
// digest. Written after every claim (atomically); read back to skip the claims already
// judged. Nothing stored is trusted as it stands (check_checkpoint).
struct Checkpoint {
  ordered_json done = ordered_json::object();  // id -> {"json": ..., "text": ..., "digest": ...}
};

ordered_json checkpoint_options(const VerifyOptions& o) {
  ordered_json j{{"seed", o.seed}, {"budget", o.budget}, {"method", o.method}};
  if (o.prove) j["prove"] = true, j["timeout"] = o.timeout;  // (absent otherwise: old checkpoints stay valid)
  return j;
}

[[noreturn]] void bad_checkpoint(const VerifyOptions& o, const std::string& reason) {
  fail("bad-checkpoint", "--checkpoint", o.checkpoint, reason, "a file written by stabgeom verify --checkpoint, or a new path");
}

// SHA-1 (Boost's) of what an entry binds: the claim's definition, the options and the
// stored result. A hand edit that is not a recomputation of this digest is caught.
std::string entry_digest(const proofs::Claim& c, const ordered_json& options, const ordered_json& json, const std::string& text) {
  boost::uuids::detail::sha1 h;
  const std::string bound = reports::claim_json(c).dump() + '\n' + options.dump() + '\n' + json.dump() + '\n' + text;
  h.process_bytes(bound.data(), bound.size());
  boost::uuids::detail::sha1::digest_type d;
  h.get_digest(d);
  std::string hex;
  char b[3];
  for (const auto x : d)
    for (std::size_t k = sizeof x; k-- > 0;) {
      std::snprintf(b, sizeof b, "%02x", static_cast<unsigned>((x >> (8 * k)) & 0xff));
      hex += b;
    }
  return hex;
}

Checkpoint load_checkpoint(const VerifyOptions& o) {
  Checkpoint cp;
  if (o.checkpoint.empty()) return cp;
  struct stat st;
  if (::stat(o.checkpoint.c_str(), &st) != 0) {
    if (errno == ENOENT) return cp;  // a new path
    bad_checkpoint(o, std::string("the file cannot be read: ") + std::strerror(errno));
  }
  std::string content;
  if (!S_ISREG(st.st_mode)) bad_checkpoint(o, "it exists and is not a regular file; it is not overwritten");
  if (!read_file(o.checkpoint, content)) bad_checkpoint(o, "it exists but cannot be read; it is not overwritten");
  ordered_json j;
  try {
    j = ordered_json::parse(content);
  } catch (const nlohmann::json::exception& e) {
    bad_checkpoint(o, std::string("the file is not a checkpoint: ") + e.what());
  }
  if (!j.is_object() || !j.contains("options") || !j.contains("done") || !j["done"].is_object())
    bad_checkpoint(o, "the file is not a checkpoint");
  if (j["options"] != checkpoint_options(o))
    fail("bad-checkpoint", "--checkpoint", o.checkpoint,
         "the checkpoint was written with other options (" + j["options"].dump() + ")",
         "the same --seed, --budget and --method, or a new path");
  for (const auto& [id, e] : j["done"].items()) {
    const bool shaped = e.is_object() && e.contains("json") && e["json"].is_object() && e.contains("text") &&
                        e["text"].is_string() && e.contains("digest") && e["digest"].is_string() &&
                        e["json"].contains("id") && e["json"]["id"] == id && e["json"].contains("verdict") &&
                        e["json"]["verdict"].is_string();
    if (!shaped) bad_checkpoint(o, "the entry of " + id + " is malformed (a missing, null or mistyped field)");
  }
  cp.done = j["done"];
  return cp;
}

// A stored verdict rebuilt as an object: what verify would have printed, for the text, the
// JSON and the report.
struct Rebuilt {
  const proofs::Claim* claim = nullptr;  // for a claim judged in parts: its worst part's
  proofs::Verdict verdict;
  double seconds = 0;
};

std::string verdict_text(const proofs::Claim& c, const proofs::Verdict& v);

// What a checkpoint entry keeps beside the JSON and the text, to rebuild the report: the
// worst part's label, the representative point, the claim's time.
ordered_json report_data(const Item& item, const proofs::Claim& worst, const proofs::Verdict& v, double seconds) {
  ordered_json r{{"seconds", seconds}};
  if (item.file)
    for (const auto& inst : item.file->instances)
      for (const auto& part : inst.parts)
        if (&part.claim == &worst) r["part"] = part.label;
  if (v.representative) r["representative"] = proofs::format_point(worst, *v.representative);
  return r;
}

// A stored field that names nothing this run knows (a part label, a verdict, a strength).
struct Malformed {
  std::string what;
};

// The verdict from its JSON (verdict_json's inverse), the points re-evaluated exactly.
// Throws Malformed or nlohmann's exceptions on a bad field, Error on a point outside the claim.
Rebuilt rebuild(const Item& item, const ordered_json& j, const ordered_json& data) {
  Rebuilt r;
  r.claim = item.claim;
  if (item.file) {
    r.claim = nullptr;
    const std::string label = data.value("part", std::string());
    for (const auto& inst : item.file->instances)
      for (const auto& part : inst.parts)
        if (part.label == label && !r.claim) r.claim = &part.claim;
    if (!r.claim) throw Malformed{"no part labelled \"" + label + "\""};
  }
  const proofs::Claim& c = *r.claim;
  proofs::Verdict& v = r.verdict;
  auto point = [&](const ordered_json& params) {
    std::string text;
    for (const auto& [name, value] : params.items()) text += (text.empty() ? "" : ",") + name + "=" + value.get<std::string>();
    return proofs::parse_point(c, text, "--checkpoint");
  };
  auto named = [](const auto& found, const std::string& what) {
    if (!found) throw Malformed{"no such " + what};
    return *found;
  };
  v.id = j.at("id").get<std::string>();
  v.verdict = named(proofs::outcome_named(j.at("verdict").get<std::string>()), "verdict");
  v.strength = named(proofs::strength_named(j.value("strength", std::string())), "strength");
  v.reason = j.at("reason").get<std::string>();
  if (j.contains("certificate")) v.certificate = proofs::certificate_at(c, point(j["certificate"].at("params")));
  if (j.contains("found")) v.found = proofs::certificate_at(c, point(j["found"].at("params")));
  else if (v.certificate) v.found = v.certificate;
  v.instances = j.at("points_drawn").get<long>();
  v.hypothesis_held = j.at("hypothesis_held").get<long>();
  v.decided = j.at("decided").get<long>();
  v.method = j.at("method").get<std::string>();
  v.evaluations = j.value("evaluations", 0L);
  v.evaluations_to_certificate = j.value("evaluations_to_certificate", -1L);
  if (j.contains("worst_case")) {
    v.worst_case = proofs::certificate_at(c, point(j["worst_case"].at("params")));
    v.worst_margin = j["worst_case"].at("margin").get<double>();
  }
  v.interrupted = j.value("interrupted", false);
  v.backend = j.value("backend", std::string());
  v.encoding = j.value("encoding", std::string());
  v.seconds = j.value("seconds", 0.0);
  v.confirmation = j.value("confirmation", std::string());
  if (j.contains("agreed_by")) v.agreed = j["agreed_by"].get<std::vector<std::string>>();
  v.seed = j.at("seed").get<std::uint64_t>();
  v.budget = j.at("budget").get<long>();
  if (j.contains("parts"))
    for (const auto& x : j["parts"]) {
      proofs::PartVerdict p;
      p.label = x.at("label").get<std::string>();
      p.direction = x.value("direction", std::string());
      for (const auto& inst : item.file ? item.file->instances : std::vector<proofs::FileClaim::Instance>{})
        for (const auto& part : inst.parts)
          if (part.label == p.label) p.families = inst.families;
      p.verdict = named(proofs::outcome_named(x.at("verdict").get<std::string>()), "verdict");
      p.strength = named(proofs::strength_named(x.value("strength", std::string())), "strength");
      p.reason = x.at("reason").get<std::string>();
      p.recheck = x.value("recheck", std::string());
      p.backend = x.value("backend", std::string());
      p.encoding = x.value("encoding", std::string());
      p.seconds = x.value("seconds", 0.0);
      if (x.contains("agreed_by")) p.agreed = x["agreed_by"].get<std::vector<std::string>>();
      v.parts.push_back(p);
    }
  if (data.contains("representative")) v.representative = proofs::parse_point(c, data["representative"].get<std::string>(), "--checkpoint");
  r.seconds = data.value("seconds", 0.0);
  return r;
}

// Every stored entry this run would use is rebuilt and re-checked before anything is
// judged: its digest (the claim's definition, the options, the result), then the verdict is
// rebuilt from the stored fields with every stored point re-evaluated exactly (a
// refutation's certificate must still be violated), and the rebuilt verdict must print as
// the stored JSON and text, byte for byte. Anything else is bad-checkpoint, naming the claim.
std::map<std::string, Rebuilt> check_checkpoint(const VerifyOptions& o, const Checkpoint& cp, const std::vector<Item>& items) {
  const ordered_json options = checkpoint_options(o);
  std::map<std::string, Rebuilt> out;
  for (const Item& item : items) {
    if (!cp.done.contains(item.claim->id)) continue;
    const ordered_json& e = cp.done[item.claim->id];
    const std::string& id = item.claim->id;
    const ordered_json data = e.contains("report") ? e["report"] : ordered_json();
    if (!data.is_object()) bad_checkpoint(o, "the entry of " + id + " is malformed (no report data)");
    if (e["digest"] != entry_digest(*item.claim, options, e["json"], e["text"].get<std::string>() + data.dump()))
      bad_checkpoint(o, "the entry of " + id + " does not match its digest: it was edited, or written for another definition of the claim");
    try {
      Rebuilt r = rebuild(item, e["json"], data);
      if (r.verdict.verdict == proofs::Outcome::refuted &&
          !(r.verdict.certificate && r.verdict.certificate->evaluation.violated()))
        bad_checkpoint(o, "the certificate of " + id + " does not refute the claim when re-checked exactly");
      if (verdict_json(*r.claim, r.verdict) != e["json"] || verdict_text(*r.claim, r.verdict) != e["text"])
        bad_checkpoint(o, "the entry of " + id + " does not rebuild into the verdict it stores");
      out.emplace(id, std::move(r));
    } catch (const Malformed& x) {
      bad_checkpoint(o, "the entry of " + id + " is malformed (" + x.what + ")");
    } catch (const nlohmann::json::exception& x) {
      bad_checkpoint(o, "the entry of " + id + " is malformed (" + x.what() + ")");
    } catch (const Error& x) {
      if (x.id() == "bad-checkpoint") throw;
      bad_checkpoint(o, "the entry of " + id + " holds a point that is not the claim's (" + x.what() + ")");
    }
  }
  return out;
}

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return buf;
}

// SIGINT / SIGTERM stop the search cleanly: the verdicts keep what was found.
std::atomic<bool> g_interrupt{false};
extern "C" void on_interrupt(int) { g_interrupt = true; }

int run_list(const ListOptions& o, std::ostream& out) {
  if (o.json) {
    auto a = ordered_json::array();
    for (const auto& c : proofs::catalogue()) a.push_back(claim_json(c));
    out << a.dump(2) << '\n';
    return 0;
  }
  for (const auto& c : proofs::catalogue()) out << c.id << "  " << c.statement << '\n';
  return 0;
}

// Exit codes of check (for users' CI): 0 the expectation matched (or none was given),
// 1 it did not, 3 the evaluation could not decide what the expectation needs; bad input
// is 2 (main.cpp).
int check_exit_code(const CheckOptions& o, const proofs::Evaluation& e) {
  if (o.expect.empty()) return 0;
  const bool decided = e.hypothesis == proofs::Truth::no ||
                       (e.hypothesis == proofs::Truth::yes && e.conclusion != proofs::Truth::unknown);
  if (!decided) return 3;
  return e.violated() == (o.expect == "violated") ? 0 : 1;
}

// One line per part of a claim judged in parts (a degree family, an iff's directions).
std::string parts_text(const proofs::Verdict& v) {
  std::string t;
  for (const auto& p : v.parts) {
    t += "  " + p.label + ": " + proofs::verdict_label(p.verdict, p.strength);
    if (!p.recheck.empty()) t += " — re-check: " + p.recheck;
    t += "\n";
  }
  return t;
}

// A verdict as verify and prove print it: the verdict, the reason, the re-check command,
// where a refuted claim fails and its corrected form, the degrees in runs, and the parts.
std::string verdict_text(const proofs::Claim& c, const proofs::Verdict& v) {
  std::string t = c.id + ": " + proofs::verdict_label(v.verdict, v.strength) + "\n  " + v.reason + '\n';
  if (v.certificate) t += "  re-check: " + v.certificate->recheck + '\n';
  if (v.verdict == proofs::Outcome::refuted && c.fails_where) t += "  fails: " + *c.fails_where + '\n';
  if (v.verdict == proofs::Outcome::refuted && c.corrected_by) t += "  corrected form: " + *c.corrected_by + '\n';
  if (const std::string d = proofs::degree_summary(v); !d.empty()) t += "  by degree: " + d + '\n';
  return t + parts_text(v);
}

// A unit's verdict rebuilt on rank 0 from what the unit sent (its JSON, text and report
// data), as a checkpoint entry is: the merged output is the same for any number of ranks.
// The unit is our own computation, so a verdict that does not survive is a bug.
Rebuilt received(const Item& item, const ordered_json& unit) {
  try {
    Rebuilt r = rebuild(item, unit.at("json"), unit.at("report"));
    STABGEOM_CHECK(verdict_json(*r.claim, r.verdict) == unit["json"] && verdict_text(*r.claim, r.verdict) == unit.at("text"),
                   "the verdict of " + item.claim->id + " does not rebuild from its unit's result");
    return r;
  } catch (const Malformed& x) {
    throw InternalError("the unit result of " + item.claim->id + " is malformed: " + x.what);
  } catch (const nlohmann::json::exception& x) {
    throw InternalError("the unit result of " + item.claim->id + " is malformed: " + x.what());
  } catch (const Error& x) {
    throw InternalError("the unit result of " + item.claim->id + " holds a point that is not the claim's: " + x.what());
  }
}

// What a unit sends back: the verdict of `c` (a whole claim, or one part of a claim judged
// in parts) as JSON, text and report data; `target` is what rebuilds it.
ordered_json unit_result(const Item& target, const proofs::Claim& c, const proofs::Verdict& v, double seconds) {
  return ordered_json{{"json", verdict_json(c, v)},
                      {"text", verdict_text(c, v)},
                      {"report", report_data(target, c, v, seconds)},
                      {"interrupted", v.interrupted}};
}

// The units of a run: one per part of a claim judged in parts (a degree of a family, a
// direction of an iff), one per other claim. Rank 0 combines a claim's verdict from its
// parts' as a plain run does (judge_file_parts), from the verdicts rebuilt out of what
// the units sent, so the output is the same for any number of ranks.
class Plan {
 public:
  struct Unit {
    std::size_t item;
    const proofs::FileClaim::Part* part;  // null: the whole claim
  };

  // The units of every claim of `items`.
  explicit Plan(const std::vector<Item>& items) : Plan(items, every(items.size())) {}
  // The units of the claims which[0], which[1], ... of `items`.
  Plan(const std::vector<Item>& items, const std::vector<std::uint64_t>& which) : items_(items) {
    for (const auto k : which) {
      const Item& item = items[k];
      auto& mine = of_item_[k];
      if (item.file)
        for (const auto& inst : item.file->instances)
          for (const auto& part : inst.parts) mine.push_back(units_.size()), units_.push_back({k, &part});
      else
        mine.push_back(units_.size()), units_.push_back({k, nullptr});
    }
    results_.resize(units_.size());
  }

  const std::vector<Unit>& units() const { return units_; }

  // Expected cost, for the order in which ranks take units (longest first): the number of
  // parameters searched, plus one.
  std::vector<double> costs() const {
    std::vector<double> c;
    for (const Unit& u : units_) c.push_back(static_cast<double>(1 + claim_of(u).parameters.size()));
    return c;
  }

  const proofs::Claim& claim_of(const Unit& u) const { return u.part ? u.part->claim : *items_[u.item].claim; }
  // What rebuilds a unit's verdict: its part alone, or the claim.
  Item target_of(const Unit& u) const { return u.part ? Item{&u.part->claim, nullptr} : items_[u.item]; }

  // Rank 0: unit u finished. Returns its claim's index once every unit of the claim has.
  std::optional<std::size_t> finished(std::size_t u, const ordered_json& result) {
    results_[u] = result;
    for (const auto k : of_item_.at(units_[u].item))
      if (results_[k].is_null()) return std::nullopt;
    return units_[u].item;
  }

  // Did a unit of claim k fail (an error, raised by combined())?
  bool failed(std::size_t k) const {
    for (const auto u : of_item_.at(k))
      if (!results_[u].contains("ok")) return true;
    return false;
  }

  // Claim k's verdict, combined from its units (once all are finished).
  const Rebuilt& combined(std::size_t k) {
    if (const auto it = combined_.find(k); it != combined_.end()) return it->second;
    const Item& item = items_[k];
    const auto& mine = of_item_.at(k);
    Rebuilt r;
    if (!item.file) {
      r = received(item, cluster::raise(results_[mine.front()]));
    } else {
      std::map<const proofs::FileClaim::Part*, Rebuilt> parts;
      for (const auto u : mine) {
        parts.emplace(units_[u].part, received(target_of(units_[u]), cluster::raise(results_[u])));
        r.seconds += parts.at(units_[u].part).seconds;
      }
      r.verdict = proofs::judge_file_parts(
          *item.file, [&](const proofs::FileClaim::Part& p) { return parts.at(&p).verdict; }, r.claim);
    }
    return combined_.emplace(k, std::move(r)).first->second;
  }

  // Claim k's JSON, text and report data, as a checkpoint entry stores them.
  ordered_json entry(std::size_t k) {
    const Rebuilt& r = combined(k);
    return unit_result(items_[k], *r.claim, r.verdict, r.seconds);
  }

  // The files its units sent (the solver inputs of prove --out), in part order.
  std::vector<std::pair<std::string, std::string>> files(std::size_t k) const {
    std::vector<std::pair<std::string, std::string>> f;
    for (const auto u : of_item_.at(k))
      if (results_[u].contains("ok") && results_[u]["ok"].contains("files"))
        for (const auto& x : results_[u]["ok"]["files"]) f.push_back({x[0].get<std::string>(), x[1].get<std::string>()});
    return f;
  }

  // The wall time of every unit that ran, for run.json.
  std::vector<reports::RunRecord::Unit> unit_times() const {
    std::vector<reports::RunRecord::Unit> t;
    for (std::size_t u = 0; u < units_.size(); ++u)
      if (results_[u].contains("ok"))
        t.push_back({items_[units_[u].item].claim->id, units_[u].part ? units_[u].part->label : "",
                     results_[u]["ok"]["report"].value("seconds", 0.0)});
    return t;
  }

  // Rank 0, after the run: every unit's result (cluster::run's).
  void take(std::vector<ordered_json> results) {
    for (std::size_t u = 0; u < results.size(); ++u)
      if (results_[u].is_null()) results_[u] = std::move(results[u]);
  }

 private:
  static std::vector<std::uint64_t> every(std::size_t n) {
    std::vector<std::uint64_t> all(n);
    std::iota(all.begin(), all.end(), std::uint64_t{0});
    return all;
  }

  const std::vector<Item>& items_;
  std::vector<Unit> units_;
  std::map<std::size_t, std::vector<std::size_t>> of_item_;
  std::vector<ordered_json> results_;
  std::map<std::size_t, Rebuilt> combined_;
};

// A point as it travels between ranks: its values as exact rationals, in parameter order.
ordered_json point_json(const proofs::Point& p) {
  auto a = ordered_json::array();
  for (const auto& q : p.values) a.push_back(to_string(q));
  return a;
}

proofs::Point point_of(const ordered_json& j, const proofs::Claim& c, const std::string& what) {
  proofs::Point p;
  for (const auto& x : j) p.values.push_back(parse_rational(x.get<std::string>(), what));
  STABGEOM_CHECK(p.values.size() == c.parameters.size(), what + " has the wrong number of values");
  return p;
}

// A unit's wall time, as cluster::run measured it beside its result.
double unit_seconds(const ordered_json& result) { return result.value("seconds", 0.0); }

// The time of the units a unit waited for (a verdict's pieces and runs, a part's provers):
// a claim's time is theirs and its verdict's.
double waited_seconds(const std::vector<ordered_json>& inputs) {
  double t = 0;
  for (const auto& r : inputs) t += unit_seconds(r);
  return t;
}

// A sampled verdict in units: the exact baseline's points in pieces of
// proofs::kBaselinePiece, side by side on the ranks, then the verdict unit, which waits for
// them, joins them (baseline_verdict) and runs the NLopt search. In a plain run the units
// run in index order, each claim's pieces just before its verdict: the work of
// verify_search, in the same order.
class Sampling {
 public:
  struct Slot {
    std::size_t of;  // the plan's unit
    long piece;      // a piece of the baseline, or -1
    int run = -1;    // a run of the search, or -1 (both -1: the verdict)
  };

  // `sampled(p)`: whether plan unit p samples (a part that the decision procedure decides
  // does not). With `runs`, each of the search's NLopt runs is a unit too (waiting for the
  // pieces: whether the baseline refuted the claim steers them); without, the verdict
  // unit runs them on its threads.
  Sampling(const Plan& plan, const std::function<bool(std::size_t)>& sampled, long budget, bool runs = false)
      : plan_(plan), budget_(budget) {
    const std::vector<double> costs = plan.costs();
    for (std::size_t p = 0; p < plan.units().size(); ++p) {
      std::vector<std::size_t> mine;
      if (sampled(p)) {
        // A piece is expected to cost its share of the claim's points.
        const long points = proofs::baseline_points(plan.claim_of(plan.units()[p]), budget);
        for (long k = 0; k * proofs::kBaselinePiece < points; ++k) {
          mine.push_back(slots_.size());
          slots_.push_back({p, k});
          const long size = std::min(proofs::kBaselinePiece, points - k * proofs::kBaselinePiece);
          units.cost.push_back(costs[p] * static_cast<double>(size) / static_cast<double>(points));
          units.after.emplace_back();
        }
        if (runs) {
          const std::vector<std::size_t> pieces = mine;
          for (int r = 0; r < proofs::kSearchRuns; ++r) {
            mine.push_back(slots_.size());
            slots_.push_back({p, -1, r});
            units.cost.push_back(costs[p] / proofs::kSearchRuns);
            units.after.push_back(pieces);
          }
        }
      }
      verdict_.push_back(slots_.size());
      slots_.push_back({p, -1});
      units.cost.push_back(costs[p]);
      units.after.push_back(std::move(mine));
    }
  }

  const Slot& slot(std::size_t u) const { return slots_[u]; }

  // A piece's unit: its points, evaluated.
  ordered_json piece(std::size_t u, std::uint64_t seed, const std::atomic<bool>* interrupt) const {
    const Slot& s = slots_[u];
    const proofs::Claim& c = plan_.claim_of(plan_.units()[s.of]);
    const long points = proofs::baseline_points(c, budget_);
    const long begin = s.piece * proofs::kBaselinePiece, end = std::min(points, begin + proofs::kBaselinePiece);
    const proofs::BaselinePiece b = proofs::baseline_piece(c, {seed, budget_, interrupt}, begin, end);
    auto point = [](const std::optional<proofs::Point>& p) { return p ? point_json(*p) : ordered_json(); };
    return ordered_json{{"begin", b.begin},
                        {"instances", b.instances},
                        {"hypothesis_held", b.hypothesis_held},
                        {"decided", b.decided},
                        {"hypothesis_undecided", b.hypothesis_undecided},
                        {"first_drawn", point(b.first_drawn)},
                        {"first_decided", point(b.first_decided)},
                        {"undecided_reason", b.undecided_reason},
                        {"violated", point(b.violated)},
                        {"interrupted", b.interrupted}};
  }

  // A run's unit, from the pieces' results: the run, or null where the search makes none.
  ordered_json run(std::size_t u, const proofs::SearchOptions& so, const std::vector<ordered_json>& pieces) const {
    const Slot& s = slots_[u];
    const proofs::Claim& c = plan_.claim_of(plan_.units()[s.of]);
    const std::optional<bool> refuted = proofs::baseline_refutes(Sampling::pieces(c, pieces));
    if (!refuted) return ordered_json{{"run", nullptr}};  // the verdict is "interrupted"
    const auto r = proofs::search_run(c, so, *refuted, s.run);
    if (!r) return ordered_json{{"run", nullptr}};
    auto hex = [](double x) {
      char b[40];
      std::snprintf(b, sizeof b, "%a", x);  // exact: the merge must see the bits the run saw
      return std::string(b);
    };
    auto hexes = [&](const std::vector<double>& xs) {
      auto a = ordered_json::array();
      for (const double x : xs) a.push_back(hex(x));
      return a;
    };
    auto candidates = ordered_json::array();
    for (const auto& x : r->candidates) candidates.push_back(hexes(x));
    return ordered_json{{"run",
                         {{"candidates", candidates},
                          {"candidate_at", r->candidate_at},
                          {"best", hex(r->best)},
                          {"best_u", hexes(r->best_u)},
                          {"best_at", r->best_at},
                          {"evaluations", r->evaluations}}}};
  }

  // The verdict unit's inputs: the pieces' results, then (with runs) the runs'.
  std::pair<std::vector<ordered_json>, std::vector<ordered_json>> inputs(std::size_t u, const std::vector<ordered_json>& all) const {
    std::vector<ordered_json> pieces, runs;
    for (std::size_t i = 0; i < all.size(); ++i) {
      const Slot& s = slots_[units.after[u][i]];
      (s.run >= 0 ? runs : pieces).push_back(all[i]);
    }
    return {pieces, runs};
  }

  // The runs back from their results (all of them, or none where the search made none).
  static std::optional<std::vector<proofs::SearchRunResult>> runs(const std::vector<ordered_json>& results) {
    std::vector<proofs::SearchRunResult> v;
    auto real = [](const ordered_json& j) {
      const std::string t = j.get<std::string>();
      char* end = nullptr;
      const double x = std::strtod(t.c_str(), &end);
      STABGEOM_CHECK(end && *end == '\0', "a search run's number " + t + " does not read back");
      return x;
    };
    auto reals = [&](const ordered_json& a) {
      std::vector<double> u;
      for (const auto& x : a) u.push_back(real(x));
      return u;
    };
    for (const auto& r : results) {
      const ordered_json& j = cluster::raise(r);
      if (j.at("run").is_null()) continue;
      const ordered_json& x = j["run"];
      proofs::SearchRunResult run;
      for (const auto& c : x.at("candidates")) run.candidates.push_back(reals(c));
      run.candidate_at = x.at("candidate_at").get<std::vector<long>>();
      run.best = real(x.at("best"));
      run.best_u = reals(x.at("best_u"));
      run.best_at = x.at("best_at").get<long>();
      run.evaluations = x.at("evaluations").get<long>();
      v.push_back(std::move(run));
    }
    if (v.empty()) return std::nullopt;
    STABGEOM_CHECK(v.size() == results.size(), "some runs of a search were made and some not");
    return v;
  }

  // The pieces back from their results.
  static std::vector<proofs::BaselinePiece> pieces(const proofs::Claim& c, const std::vector<ordered_json>& results) {
    std::vector<proofs::BaselinePiece> v;
    auto point = [&](const ordered_json& j) -> std::optional<proofs::Point> {
      if (j.is_null()) return std::nullopt;
      return point_of(j, c, "a baseline piece's point");
    };
    for (const auto& r : results) {
      const ordered_json& j = cluster::raise(r);
      proofs::BaselinePiece b;
      b.begin = j.at("begin").get<long>();
      b.instances = j.at("instances").get<long>(), b.hypothesis_held = j.at("hypothesis_held").get<long>();
      b.decided = j.at("decided").get<long>(), b.hypothesis_undecided = j.at("hypothesis_undecided").get<long>();
      b.first_drawn = point(j.at("first_drawn")), b.first_decided = point(j.at("first_decided"));
      b.undecided_reason = j.at("undecided_reason").get<std::string>();
      b.violated = point(j.at("violated"));
      b.interrupted = j.at("interrupted").get<bool>();
      v.push_back(std::move(b));
    }
    return v;
  }

  // Every unit's wall time, for run.json (before verdicts() takes the results).
  std::vector<reports::RunRecord::Work> work(const std::vector<ordered_json>& results) const {
    std::vector<reports::RunRecord::Work> w;
    for (std::size_t u = 0; u < slots_.size() && u < results.size(); ++u) {
      const Slot& s = slots_[u];
      const Plan::Unit& unit = plan_.units()[s.of];
      const std::string what = s.piece >= 0 ? "baseline piece " + std::to_string(s.piece)
                               : s.run >= 0 ? "search run " + std::to_string(s.run)
                                            : "verdict";
      w.push_back({plan_.claim_of(unit).id, unit.part ? unit.part->label : "", what, s.piece >= 0 ? 0 : s.run >= 0 ? 1 : 2,
                   unit_seconds(results[u])});
    }
    return w;
  }

  // By plan unit: the results of the verdict units.
  std::vector<ordered_json> verdicts(std::vector<ordered_json>& results) const {
    std::vector<ordered_json> v;
    for (const auto u : verdict_) v.push_back(std::move(results[u]));
    return v;
  }

  cluster::Units units;

 private:
  const Plan& plan_;
  long budget_;
  std::vector<Slot> slots_;
  std::vector<std::size_t> verdict_;  // by plan unit
};

// Under MPI the ranks are the parallelism: one search thread each unless told otherwise.
int search_threads(int threads) { return threads == 0 && cluster::size() > 1 ? 1 : threads; }

// check FILE...: every claim file judged by the same search and certification as the
// built-in claims; the exit code says whether each verdict matched its file's `expect`.
int run_check_files(const CheckOptions& o, std::ostream& out) {
  std::vector<proofs::FileClaim> files;
  cluster::agree_setup([&] {
    check_budget(o.budget);
    files = proofs::load_claim_files(o.targets);  // all or nothing: bad input runs nothing
  });
  // The units: the parts of every file; rank 0 combines each file's verdict.
  std::vector<Item> items;
  for (const auto& f : files) items.push_back({&f.claim, &f});
  Plan plan(items);
  Sampling sampling(plan, [](std::size_t) { return true; }, o.budget, cluster::size() > 1);
  cluster::Units& units = sampling.units;
  const int threads = search_threads(o.threads);
  const proofs::SearchOptions so{o.seed, o.budget, threads, 0, nullptr, false};
  units.work = [&](std::size_t u, const std::vector<ordered_json>& inputs) {
    if (sampling.slot(u).piece >= 0) return sampling.piece(u, o.seed, nullptr);
    if (sampling.slot(u).run >= 0) return sampling.run(u, so, inputs);
    const Plan::Unit& unit = plan.units()[sampling.slot(u).of];
    const auto start = std::chrono::steady_clock::now();
    const proofs::Claim& c = plan.claim_of(unit);
    const auto [pieces, run_results] = sampling.inputs(u, inputs);
    const auto baseline = Sampling::pieces(c, pieces);
    const auto runs = Sampling::runs(run_results);
    const proofs::Verdict v =
        proofs::search_after(c, so, proofs::baseline_verdict(c, {o.seed, o.budget, nullptr}, baseline), runs ? &*runs : nullptr);
    return unit_result(plan.target_of(unit), c, v,
                       waited_seconds(inputs) + std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  };
  std::vector<ordered_json> judged = cluster::run(units);
  if (cluster::rank() != 0) return 0;
  plan.take(sampling.verdicts(judged));
  int code = 0;  // inconclusive (3) outranks not as expected (1)
  auto results = ordered_json::array();
  std::string text;
  for (std::size_t k = 0; k < files.size(); ++k) {
    const proofs::FileClaim& f = files[k];
    const Rebuilt& r = plan.combined(k);
    const proofs::Verdict& v = r.verdict;
    ordered_json j = verdict_json(*r.claim, v);
    j["file"] = f.path;
    std::string status = "no expectation";
    if (f.expect) {
      j["expected"] = *f.expect;
      const bool matched = proofs::to_string(v.verdict) == *f.expect;
      j["matched"] = matched;
      if (matched) status = "as expected";
      else if (v.verdict == proofs::Outcome::inconclusive) status = "INCONCLUSIVE, expected " + *f.expect, code = 3;
      else status = "NOT as expected (" + *f.expect + ")", code = code == 3 ? 3 : 1;
    }
    text += f.path + ": " + f.claim.id + ": " + proofs::verdict_label(v.verdict, v.strength) + " — " + status + "\n  " +
            v.reason + "\n";
    if (v.certificate) text += "  re-check: " + v.certificate->recheck + "\n";
    text += parts_text(v);
    results.push_back(j);
  }
  if (o.json) out << ordered_json{{"seed", o.seed}, {"budget", o.budget}, {"claims", results}}.dump(2) << '\n';
  else out << text;
  return code;
}

int run_check(const CheckOptions& o, std::ostream& out) {
  const proofs::Claim* builtin = o.targets.size() == 1 ? proofs::find_claim(o.targets[0]) : nullptr;
  // A built-in claim whose parameters are all fixed has one point: no --params needed.
  const bool one_point = builtin && proofs::is_one_point(builtin->parameters);
  if (o.params.empty() && !one_point) {
    if (builtin)
      fail("bad-usage", "check", o.targets[0], "a built-in claim is evaluated at a point",
           "check " + o.targets[0] + " --params name=value,... (see stabgeom list --json for its parameters)");
    if (!o.expect.empty())
      fail("bad-usage", "--expect", o.expect, "claim files declare their expectation", "--expect with --params");
    return run_check_files(o, out);
  }
  if (cluster::rank() != 0) return 0;  // one point: rank 0 evaluates it alone
  if (o.targets.size() != 1)
    fail("bad-usage", "check", std::to_string(o.targets.size()) + " claims", "--params evaluates one claim",
         "check CLAIM --params ... or check FILE... (claim files)");
  std::optional<std::vector<proofs::FileClaim>> file;
  const proofs::Claim* found = proofs::find_claim(o.targets[0]);
  if (!found && o.targets[0].find(".toml") != std::string::npos) {
    file = proofs::load_claim_files(o.targets);
    found = &file->front().instance_for(o.params);
  }
  if (found && found->parts) found = &found->parts->instance_for(o.params);  // a built-in data file
  const proofs::Claim& c = found ? *found : claim_named(o.targets[0], "check");
  if (!o.expect.empty() && o.expect != "holds" && o.expect != "violated")
    fail("bad-usage", "--expect", o.expect, "no such expectation", "holds or violated");
  const proofs::Point p = proofs::parse_point(c, o.params, "--params");
  const proofs::Evaluation e = c.evaluate(p);
  ordered_json j{{"id", c.id}};
  j.update(evaluation_json(c, p, e));
  const int code = check_exit_code(o, e);
  if (!o.expect.empty()) {
    j["expected"] = o.expect;
    j["matched"] = code == 0;
  }
  if (o.json) {
    out << j.dump(2) << '\n';
    return code;
  }
  out << c.id << " at " << proofs::format_point(c, p) << '\n';
  out << "  hypothesis: " << proofs::to_string(e.hypothesis) << ", conclusion: " << proofs::to_string(e.conclusion)
      << (e.violated() ? "  => VIOLATED (exact)" : "") << '\n';
  out << "  " << e.detail << '\n';
  for (const auto& f : e.formulas)
    out << "  " << f.name << ": printed " << f.printed << ", computed " << f.computed << (f.equal ? " (equal)" : " (DIFFERENT)")
        << '\n';
  for (const auto& w : e.witnesses)
    out << "  " << w.what << ": " << w.value << (w.recheck.empty() ? "" : "\n    re-check: " + w.recheck) << '\n';
  if (!o.expect.empty())
    out << "  expected: " << o.expect << " => "
        << (code == 0 ? "matched" : code == 1 ? "NOT matched" : "undecided (inconclusive)") << '\n';
  return code;
}

int run_verify(const VerifyOptions& o, std::ostream& out) {
  std::vector<Item> items;
  std::optional<std::vector<proofs::FileClaim>> files;
  Checkpoint cp;
  std::map<std::string, Rebuilt> resumed;
  std::vector<std::uint64_t> pending;  // indices into items of the claims to judge
  cluster::agree_setup([&] {
    if ((o.all && !o.ids.empty()) || (!o.all && o.ids.empty() && o.claim_files.empty()))
      fail("bad-usage", "verify", "", "give claim ids or --all, not both and not neither",
           "verify CLAIM..., verify --all, or verify --claims FILE...");
    check_budget(o.budget);
    if (o.method != "search" && o.method != "random")
      fail("bad-usage", "--method", o.method, "no such method", "search (the default) or random");
    if (o.threads < 0 || o.threads > 256)
      fail("bad-usage", "--threads", std::to_string(o.threads), "out of range", "0 (all cores) <= N <= 256");
    if (!(o.seconds >= 0) || o.seconds > 1e6)
      fail("bad-usage", "--seconds", std::to_string(o.seconds), "out of range", "0 (no limit) <= S <= 1e6");
    // --out is checked before any claim is judged: a refusal costs nothing.
    if (o.out_given && cluster::rank() == 0) reports::check_report_dir(o.out, "--out");
    // What is judged: built-in claims, then claim files (each judged in its parts).
    if (o.all)
      for (const auto& c : proofs::catalogue()) items.push_back({&c, c.parts.get()});
    for (const auto& id : o.ids) {
      const proofs::Claim& c = claim_named(id, "verify");
      items.push_back({&c, c.parts.get()});
    }
    files = proofs::load_claim_files(o.claim_files);  // bad files: nothing runs
    for (const auto& f : *files) items.push_back({&f.claim, &f});
    if (cluster::rank() != 0) return;
    cp = load_checkpoint(o);
    resumed = check_checkpoint(o, cp, items);
    for (std::size_t k = 0; k < items.size(); ++k)
      if (!resumed.count(items[k].claim->id)) pending.push_back(k);
  });
  cluster::share(pending);
  g_interrupt = false;
  const auto run_start = std::chrono::steady_clock::now();
  std::signal(SIGINT, on_interrupt);
  std::signal(SIGTERM, on_interrupt);
  const int threads = search_threads(o.threads);
  // The units: a claim, or one part of a claim judged in parts, each sampled in pieces
  // (Sampling) unless the decision procedure decides it.
  Plan plan(items, pending);
  // Under mpirun the NLopt runs are units too, unless --seconds limits the search as a whole.
  const bool split_runs = cluster::size() > 1 && o.method != "random" && o.seconds == 0;
  Sampling sampling(plan, [&](std::size_t p) { return !(o.prove && plan.units()[p].part); }, o.budget, split_runs);
  cluster::Units& units = sampling.units;
  units.interrupt = &g_interrupt;
  const proofs::SearchOptions so{o.seed, o.budget, threads, o.seconds, &g_interrupt, !o.json};
  units.work = [&](std::size_t u, const std::vector<ordered_json>& inputs) {
    if (sampling.slot(u).piece >= 0) return sampling.piece(u, o.seed, &g_interrupt);
    if (sampling.slot(u).run >= 0) return sampling.run(u, so, inputs);
    const Plan::Unit& unit = plan.units()[sampling.slot(u).of];
    reports::fault_point("claim-judging");
    const auto start = std::chrono::steady_clock::now();
    const proofs::Claim& c = plan.claim_of(unit);
    proofs::Verdict v;
    const auto [pieces, run_results] = sampling.inputs(u, inputs);
    const std::vector<proofs::BaselinePiece> baseline = Sampling::pieces(c, pieces);
    const auto runs = Sampling::runs(run_results);
    if (g_interrupt && (baseline.empty() || (baseline.front().interrupted && baseline.front().instances == 0))) {
      v.id = c.id;
      v.verdict = proofs::Outcome::inconclusive;
      v.reason = "interrupted before this claim was judged";
      v.interrupted = true;
      v.seed = o.seed;
      v.budget = o.budget;
    } else if (unit.part && o.prove) {
      proofs::ProveOptions po;
      po.timeout = o.timeout, po.seed = o.seed, po.budget = o.budget, po.threads = threads;
      v = proofs::prove_part(*unit.part, po);
    } else {
      v = proofs::baseline_verdict(c, {o.seed, o.budget, &g_interrupt}, baseline);
      if (o.method != "random") v = proofs::search_after(c, so, v, runs ? &*runs : nullptr);
    }
    const double seconds =
        waited_seconds(inputs) + std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return unit_result(plan.target_of(unit), c, v, seconds);
  };
  // Each finished claim goes into the checkpoint at once; a claim cut short is not done:
  // a resumed run judges it again.
  units.done = [&](std::size_t u, const ordered_json& result) {
    if (sampling.slot(u).piece >= 0 || sampling.slot(u).run >= 0) return;  // not a verdict
    const std::optional<std::size_t> k = plan.finished(sampling.slot(u).of, result);
    if (o.checkpoint.empty() || !k || plan.failed(*k) || plan.combined(*k).verdict.interrupted) return;
    const ordered_json e = plan.entry(*k);
    const proofs::Claim& claim = *items[*k].claim;
    cp.done[claim.id] = {{"json", e["json"]},
                         {"text", e["text"]},
                         {"report", e["report"]},
                         {"digest", entry_digest(claim, checkpoint_options(o), e["json"],
                                                 e["text"].get<std::string>() + e["report"].dump())}};
    write_file(o.checkpoint, ordered_json{{"options", checkpoint_options(o)}, {"done", cp.done}}.dump(1) + "\n",
               "--checkpoint");
  };
  std::vector<ordered_json> judged = cluster::run(units);
  // Under mpirun the handlers stay: a rank whose work is done waits for the others, and a
  // scheduler's SIGTERM must not kill it there.
  if (cluster::size() == 1) std::signal(SIGINT, SIG_DFL), std::signal(SIGTERM, SIG_DFL);
  if (cluster::rank() != 0) return 0;
  const std::vector<reports::RunRecord::Work> work = sampling.work(judged);
  plan.take(sampling.verdicts(judged));
  // The merge, in the claims' order: resumed entries and judged units alike.
  auto results = ordered_json::array();
  std::string text;
  std::vector<reports::ReportEntry> entries;
  for (std::size_t k = 0; k < items.size(); ++k) {
    const auto it = resumed.find(items[k].claim->id);  // rebuilt and re-checked
    const Rebuilt& r = it != resumed.end() ? it->second : plan.combined(k);
    results.push_back(verdict_json(*r.claim, r.verdict));
    text += verdict_text(*r.claim, r.verdict);
    if (!o.out.empty()) entries.push_back({r.claim, r.verdict, r.seconds, {}});
  }
  if (!o.out.empty()) {
    reports::RunRecord run;
    run.seed = o.seed, run.budget = o.budget, run.method = o.method, run.threads = o.threads;
    run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - run_start).count();
    run.started = utc_now();
    run.ranks = cluster::size();
    run.units = plan.unit_times();
    run.work = work;
    reports::write_report(o.out, entries, run, "--out");
  }
  if (o.json)
    out << ordered_json{{"seed", o.seed}, {"budget", o.budget}, {"method", o.method}, {"claims", results}}.dump(2) << '\n';
  else out << text;
  return 0;
}

// A prover's answer as it travels between ranks, and back (the model's values exactly).
ordered_json answered_json(const proofs::Answered& x) {
  const auto& a = x.attempt;
  ordered_json j{{"backend", x.backend},
                 {"answer", std::string(proofs::solve::to_string(a.answer))},
                 {"encoding", std::string(proofs::solve::to_string(a.encoding))},
                 {"seconds", a.seconds},
                 {"note", a.note},
                 {"smt2", a.smt2},
                 {"qepcad", a.qepcad},
                 {"qepcad_cells", a.qepcad_cells}};
  if (a.model) j["model"] = point_json(*a.model);
  return j;
}

proofs::Answered answered_of(const ordered_json& j, const proofs::Claim& claim) {
  namespace solve = proofs::solve;
  proofs::Answered x;
  x.backend = j.at("backend").get<std::string>();
  auto& a = x.attempt;
  const std::string answer = j.at("answer").get<std::string>(), encoding = j.at("encoding").get<std::string>();
  bool known = false;
  for (const auto v : {solve::Answer::unsat, solve::Answer::sat, solve::Answer::bad_model, solve::Answer::exists,
                       solve::Answer::unknown, solve::Answer::unsupported})
    if (solve::to_string(v) == answer) a.answer = v, known = true;
  STABGEOM_CHECK(known, "a prover's answer " + answer + " is not one stabgeom gives");
  known = false;
  for (const auto e : {solve::Encoding::lienard_chipart, solve::Encoding::routh})
    if (solve::to_string(e) == encoding) a.encoding = e, known = true;
  STABGEOM_CHECK(known, "a prover's encoding " + encoding + " is not one stabgeom has");
  a.seconds = j.at("seconds").get<double>();
  a.note = j.at("note").get<std::string>();
  a.smt2 = j.at("smt2").get<std::string>();
  a.qepcad = j.at("qepcad").get<std::string>();
  a.qepcad_cells = j.at("qepcad_cells").get<long>();
  if (j.contains("model")) a.model = point_of(j["model"], claim, "a prover's model");
  return x;
}

struct ProveCommandOptions {
  std::vector<std::string> targets;  // claim ids or claim files
  bool all = false;                  // every built-in claim
  double timeout = 20;
  std::string backend = "all";
  std::uint64_t seed = 1;
  long budget = 200;
  int threads = 0;
  bool json = false;
  std::string out;
  bool out_given = false;
};

// prove: every part of each claim stated in the claim language goes to the decision
// procedure; a C++ claim has no formula to encode and keeps its sampling verdict.
int run_prove(const ProveCommandOptions& o, std::ostream& out) {
  std::vector<Item> items;
  std::vector<proofs::FileClaim> files;
  cluster::agree_setup([&] {
    if (o.all == !o.targets.empty())
      fail("bad-usage", "prove", "", "give claim ids or files, or --all; not both and not neither",
           "prove CLAIM|FILE... or prove --all");
    check_budget(o.budget);
    if (!(o.timeout > 0) || o.timeout > 3600)
      fail("bad-usage", "--timeout", std::to_string(o.timeout), "out of range", "0 < S <= 3600 seconds per encoding and part");
    if (o.backend != "z3" && o.backend != "qepcad" && o.backend != "all")
      fail("bad-usage", "--backend", o.backend, "no such back-end", "z3, qepcad or all");
    if (o.out_given && cluster::rank() == 0) reports::check_report_dir(o.out, "--out");  // before any claim is judged
    std::vector<std::string> file_paths;
    for (const auto& t : o.targets)
      if (!proofs::find_claim(t)) file_paths.push_back(t);
    files = proofs::load_claim_files(file_paths);  // bad input: nothing runs
    if (o.all)
      for (const auto& c : proofs::catalogue()) items.push_back({&c, c.parts.get()});
    std::size_t next_file = 0;
    for (const auto& t : o.targets) {
      if (const proofs::Claim* c = proofs::find_claim(t)) items.push_back({c, c->parts.get()});
      else items.push_back({&files[next_file].claim, &files[next_file]}), ++next_file;
    }
  });
  const int threads = search_threads(o.threads);
  proofs::ProveOptions po;
  po.timeout = o.timeout, po.seed = o.seed, po.budget = o.budget, po.threads = threads;
  po.backend = o.backend == "z3" ? proofs::Backend::z3 : o.backend == "qepcad" ? proofs::Backend::qepcad : proofs::Backend::all;
  const auto run_start = std::chrono::steady_clock::now();
  // The units: each prover of the portfolio on each part of a claim in the claim language
  // (one back-end with one encoding, side by side on the ranks), then the part's verdict
  // from their answers; a C++ claim is one unit. With --out each part's solver inputs
  // travel with its verdict.
  Plan plan(items);
  const std::vector<proofs::Prover> provers = proofs::portfolio(po);
  struct ProveUnit {
    std::size_t of;  // the plan's unit
    int prover;      // into provers; -1: the verdict
  };
  std::vector<ProveUnit> kinds;
  std::vector<std::size_t> verdict_unit;  // by plan unit
  cluster::Units units;
  const std::vector<double> plan_costs = plan.costs();
  for (std::size_t p = 0; p < plan.units().size(); ++p) {
    const double cost = plan_costs[p];
    std::vector<std::size_t> asked;  // the part's prover units, by prover
    if (plan.units()[p].part)
      for (std::size_t k = 0; k < provers.size(); ++k) {
        std::vector<std::size_t> waits;
        for (const auto i : proofs::waits_for(provers, k)) waits.push_back(asked[i]);
        asked.push_back(kinds.size());
        kinds.push_back({p, static_cast<int>(k)});
        units.cost.push_back(2 * cost);  // before the verdicts, which wait for them
        units.after.push_back(std::move(waits));
      }
    verdict_unit.push_back(kinds.size());
    kinds.push_back({p, -1});
    units.cost.push_back(cost);
    units.after.push_back(asked);
  }
  units.work = [&](std::size_t u, const std::vector<ordered_json>& answers) {
    const ProveUnit& kind = kinds[u];
    const Plan::Unit& unit = plan.units()[kind.of];
    const auto start = std::chrono::steady_clock::now();
    auto since = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
    if (kind.prover >= 0) {
      const proofs::Prover& prover = provers[static_cast<std::size_t>(kind.prover)];
      std::vector<proofs::Answered> waited;
      for (const auto& a : answers) waited.push_back(answered_of(cluster::raise(a), unit.part->claim));
      if (!proofs::asked(prover, waited)) return ordered_json{{"asked", false}};
      return answered_json(proofs::ask(*unit.part, prover, po.timeout));
    }
    reports::fault_point("claim-judging");
    const proofs::Claim& c = plan.claim_of(unit);
    proofs::Verdict v;
    std::vector<proofs::SolverInput> inputs;
    if (unit.part) {
      std::vector<proofs::Answered> said;
      for (const auto& a : answers) {
        const ordered_json& ok = cluster::raise(a);
        if (ok.value("asked", true)) said.push_back(answered_of(ok, unit.part->claim));
      }
      v = proofs::conclude(*unit.part, po, said, &inputs);
    } else {
      v = proofs::verify_search(c, {o.seed, o.budget, threads, 0, nullptr, false});
      v.reason += "; not tried by a decision procedure: a C++ claim, not stated in the claim language";
    }
    const double seconds = waited_seconds(answers) + since();  // the provers' time and this unit's
    auto report_files = ordered_json::array();
    if (!o.out.empty())
      for (const auto& in : inputs) {
        const std::string stem = command_lines::solver_input_stem(c.id, in.label) + "." + in.encoding;
        if (in.format == "qepcad") {
          // QEPCAD B reads no comments: its informal description (the first line) says what it is.
          const std::string name = stem + ".qepcad";
          report_files.push_back({name, in.text});
          report_files.push_back({name + ".sh", "# " + c.id + (in.label.empty() ? "" : " (" + in.label + ")") +
                                                    ": QEPCAD B on the negation; FALSE is a proof.\n" +
                                                    proofs::solve::qepcad_command(name, in.qepcad_cells) + "\n"});
        } else {
          const std::string name = stem + ".smt2";
          report_files.push_back({name, "; " + c.id + (in.label.empty() ? "" : " (" + in.label + ")") + ", the " +
                                            in.encoding + " encoding of the negation: unsat is a proof.\n; rerun without stabgeom: z3 " +
                                            name + "\n" + in.text});
        }
      }
    ordered_json r = unit_result(plan.target_of(unit), c, v, seconds);
    r["files"] = std::move(report_files);
    return r;
  };
  std::vector<ordered_json> proved = cluster::run(units);
  if (cluster::rank() != 0) return 0;
  std::vector<reports::RunRecord::Work> work;  // every unit's wall time, for run.json
  for (std::size_t u = 0; u < kinds.size() && u < proved.size(); ++u) {
    const Plan::Unit& unit = plan.units()[kinds[u].of];
    std::string what = "verdict";
    int stage = 2;
    if (kinds[u].prover >= 0) {
      const proofs::Prover& p = provers[static_cast<std::size_t>(kinds[u].prover)];
      what = std::string(p.backend == proofs::Backend::qepcad ? "qepcad" : "z3") + " (" +
             std::string(proofs::solve::to_string(p.encoding)) + ")";
      stage = p.backend == proofs::Backend::qepcad ? 1 : 0;
    }
    work.push_back({plan.claim_of(unit).id, unit.part ? unit.part->label : "", what, stage, unit_seconds(proved[u])});
  }
  std::vector<ordered_json> verdicts;  // by plan unit
  for (const std::size_t u : verdict_unit) verdicts.push_back(std::move(proved[u]));
  plan.take(std::move(verdicts));
  auto results = ordered_json::array();
  std::string text;
  std::vector<reports::ReportEntry> entries;
  for (std::size_t k = 0; k < items.size(); ++k) {
    const Rebuilt& r = plan.combined(k);
    text += verdict_text(*r.claim, r.verdict);
    results.push_back(verdict_json(*r.claim, r.verdict));
    if (!o.out.empty()) entries.push_back({r.claim, r.verdict, r.seconds, plan.files(k)});
  }
  if (!o.out.empty()) {
    reports::RunRecord run;
    run.seed = o.seed, run.budget = o.budget, run.method = "prove", run.threads = o.threads;
    run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - run_start).count();
    run.started = utc_now();
    run.ranks = cluster::size();
    run.units = plan.unit_times();
    run.work = work;
    reports::write_report(o.out, entries, run, "--out");
  }
  if (o.json)
    out << ordered_json{{"timeout", o.timeout}, {"backend", o.backend}, {"seed", o.seed}, {"budget", o.budget}, {"claims", results}}.dump(2)
        << '\n';
  else out << text;
  return 0;
}

}  // namespace

void add_claims_commands(CLI::App& app, Action& action) {
  {
    auto o = std::make_shared<ListOptions>();
    CLI::App* sub = app.add_subcommand("list", "The built-in claims: id, source, statement");
    sub->add_flag("--json", o->json, "Print JSON: a list of claims with id, source, statement, parameters, ...");
    sub->callback([o, &action] { action = [o](std::ostream& out) { return run_list(*o, out); }; });
  }
  {
    auto o = std::make_shared<CheckOptions>();
    CLI::App* sub = app.add_subcommand("check", "Evaluate one claim exactly at one point of its parameter space");
    sub->add_option("claims", o->targets, "A built-in claim's id (with --params), or claim files (TOML)")->required();
    sub->add_option("--params", o->params, "name=value,... exact rationals, e.g. a2=60,a3=54: evaluate at one point");
    sub->add_option("--seed", o->seed, "Claim files: seed of the search")->check(seed_validator())->capture_default_str();
    sub->add_option("--budget", o->budget, "Claim files: exact points (and 20x as many margin evaluations)")
        ->capture_default_str();
    sub->add_option("--threads", o->threads, "Claim files: search threads (0: all cores)")->capture_default_str();
    sub->add_option("--expect", o->expect,
                    "holds or violated: exit 0 when the evaluation matches, 1 when not, 3 when undecided");
    sub->add_flag("--json", o->json, "Print JSON: hypothesis, conclusion, violated, detail, witnesses, formulas");
    sub->callback([o, &action] {
      cluster::set_distributed();  // claim files are shared out; --params runs on rank 0
      action = [o](std::ostream& out) { return run_check(*o, out); };
    });
  }
  {
    auto o = std::make_shared<VerifyOptions>();
    CLI::App* sub = app.add_subcommand("verify", "Judge claims: refuted (with certificate), confirmed or inconclusive");
    sub->add_option("claims", o->ids, "Claim ids");
    sub->add_flag("--all", o->all, "Every built-in claim");
    sub->add_option("--seed", o->seed, "Seed of the sampling")->check(seed_validator())->capture_default_str();
    sub->add_option("--budget", o->budget, "Exact points per claim (and 20x as many margin evaluations)")
        ->capture_default_str();
    sub->add_option("--method", o->method, "search (random baseline, then NLopt) or random")->capture_default_str();
    sub->add_option("--threads", o->threads, "Search threads (0: all cores)")->capture_default_str();
    sub->add_option("--seconds", o->seconds, "Wall-clock limit per claim for the search (0: none)")->capture_default_str();
    sub->add_option("--checkpoint", o->checkpoint,
                    "Record each judged claim in FILE; a rerun with the same options resumes from it");
    sub->add_option("--claims", o->claim_files, "Claim files (TOML) to judge beside the built-in claims");
    sub->add_flag("--prove", o->prove, "Claims stated in the claim language go to the decision procedure (see prove)");
    sub->add_option("--timeout", o->timeout, "With --prove: seconds per encoding and part")->capture_default_str();
    CLI::Option* out_option = sub->add_option(
        "--out", o->out,
        "Write the report to DIR (new, empty, or a stabgeom report): index.html, report.json, claims/ID.md, junit.xml, run.json");
    sub->add_flag("--json", o->json, "Print JSON: seed, budget, and per claim id, verdict, strength, certificate, ...");
    sub->callback([o, out_option, &action] {
      o->out_given = out_option->count() > 0;
      cluster::set_distributed();
      action = [o](std::ostream& out) { return run_verify(*o, out); };
    });
  }
  {
    auto o = std::make_shared<ProveCommandOptions>();
    CLI::App* sub = app.add_subcommand("prove", "Decide claims with decision procedures (Z3, QEPCAD B): proved, refuted, or the sampling verdict");
    sub->add_option("claims", o->targets, "Claim ids or claim files (TOML)");
    sub->add_flag("--all", o->all, "Every built-in claim (those in C++ keep their sampling verdict)");
    sub->add_option("--timeout", o->timeout, "Seconds per encoding and part")->capture_default_str();
    sub->add_option("--backend", o->backend, "z3, qepcad (QEPCAD B) or all (each proof re-checked by the others)")
        ->capture_default_str();
    sub->add_option("--seed", o->seed, "Seed of the sampling verdict where the procedure gives up")->check(seed_validator())->capture_default_str();
    sub->add_option("--budget", o->budget, "Budget of that sampling verdict")->capture_default_str();
    sub->add_option("--threads", o->threads, "Search threads (0: all cores)")->capture_default_str();
    CLI::Option* out_option =
        sub->add_option("--out", o->out, "Write the report to DIR, with each part's solver inputs as claims/*.smt2 and claims/*.qepcad");
    sub->add_flag("--json", o->json, "Print JSON: per claim id, verdict, strength, backend, encoding, seconds, certificate, degrees");
    sub->callback([o, out_option, &action] {
      o->out_given = out_option->count() > 0;
      cluster::set_distributed();
      action = [o](std::ostream& out) { return run_prove(*o, out); };
    });
  }
}

}  // namespace stabgeom::cli
