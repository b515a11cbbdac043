// stabgeom list [--json]
// stabgeom check CLAIM --params name=value,... [--json]
// stabgeom verify CLAIM... | --all [--seed S] [--budget N] [--json]
#include <nlohmann/json.hpp>

#include <ostream>

#include "cli/commands.hpp"
#include "cli/files.hpp"
#include "geom/error.hpp"
#include "proofs/claim.hpp"
#include "proofs/search.hpp"
#include "proofs/verify.hpp"

#include <atomic>
#include <csignal>

namespace stabgeom::cli {
namespace {

using nlohmann::ordered_json;

// Budgets beyond this are refused: each point costs up to tens of milliseconds.
constexpr long kMaxBudget = 1000000;

const proofs::Claim& claim_named(const std::string& id, const std::string& place) {
  if (const proofs::Claim* c = proofs::find_claim(id)) return *c;
  fail("unknown-claim", place, id, "no such claim in the catalogue", "an id from `stabgeom list`");
}

ordered_json claim_json(const proofs::Claim& c) {
  auto params = ordered_json::array();
  for (const auto& p : c.parameters) {
    ordered_json j{{"name", p.name}, {"lo", to_string(p.lo)}, {"hi", to_string(p.hi)}};
    if (p.integer) j["integer"] = true;
    params.push_back(j);
  }
  ordered_json j{{"id", c.id},          {"source", c.source},   {"statement", c.statement},
                 {"reading", c.reading}, {"parameters", params}, {"normalisation", c.normalisation}};
  if (c.proof) j["proof"] = *c.proof;
  if (c.corrected_by) j["corrected_by"] = *c.corrected_by;
  if (c.fails_where) j["fails_where"] = *c.fails_where;
  return j;
}

ordered_json evaluation_json(const proofs::Claim& c, const proofs::Point& p, const proofs::Evaluation& e) {
  ordered_json params;
  for (std::size_t i = 0; i < c.parameters.size(); ++i) params[c.parameters[i].name] = to_string(p[i]);
  auto witnesses = ordered_json::array();
  for (const auto& w : e.witnesses) witnesses.push_back({{"what", w.what}, {"value", w.value}, {"recheck", w.recheck}});
  auto formulas = ordered_json::array();
  for (const auto& f : e.formulas)
    formulas.push_back({{"name", f.name}, {"printed", f.printed}, {"computed", f.computed}, {"equal", f.equal}});
  ordered_json j{{"params", params},
                 {"hypothesis", std::string(proofs::to_string(e.hypothesis))},
                 {"conclusion", std::string(proofs::to_string(e.conclusion))},
                 {"violated", e.violated()},
                 {"detail", e.detail},
                 {"witnesses", witnesses}};
  if (!formulas.empty()) j["formulas"] = formulas;
  return j;
}

ordered_json verdict_json(const proofs::Claim& c, const proofs::Verdict& v) {
  ordered_json j{{"id", v.id}, {"source", c.source}, {"statement", c.statement}, {"verdict", v.verdict}};
  if (!v.strength.empty()) j["strength"] = v.strength;
  j["reason"] = v.reason;
  if (v.certificate) {
    j["certificate"] = evaluation_json(c, v.certificate->point, v.certificate->evaluation);
    j["certificate"]["recheck"] = v.certificate->recheck;
  }
  if (v.strength == "exact-instances") j["instances"] = v.decided;
  j["points_drawn"] = v.instances;
  j["hypothesis_held"] = v.hypothesis_held;
  j["decided"] = v.decided;
  j["method"] = v.method;
  if (v.evaluations > 0) j["evaluations"] = v.evaluations;
  if (v.evaluations_to_certificate >= 0) j["evaluations_to_certificate"] = v.evaluations_to_certificate;
  if (v.interrupted) j["interrupted"] = true;
  if (v.found && v.certificate && v.found->point.values != v.certificate->point.values) {
    j["found"] = evaluation_json(c, v.found->point, v.found->evaluation);
    j["found"]["recheck"] = v.found->recheck;
  }
  j["seed"] = v.seed;
  j["budget"] = v.budget;
  if (c.corrected_by) j["corrected_by"] = *c.corrected_by;
  if (c.fails_where && v.verdict == "refuted") j["fails_where"] = *c.fails_where;
  return j;
}

struct ListOptions {
  bool json = false;
};

struct CheckOptions {
  std::string id, params;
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
};

// The checkpoint of a verify run: the options, and each finished claim's JSON and text.
// Written after every claim (atomically); read back to skip the claims already judged.
struct Checkpoint {
  ordered_json done = ordered_json::object();  // id -> {"json": ..., "text": ...}
};

ordered_json checkpoint_options(const VerifyOptions& o) {
  return {{"seed", o.seed}, {"budget", o.budget}, {"method", o.method}};
}

Checkpoint load_checkpoint(const VerifyOptions& o) {
  Checkpoint cp;
  std::string content;
  if (o.checkpoint.empty() || !read_file(o.checkpoint, content)) return cp;
  ordered_json j;
  try {
    j = ordered_json::parse(content);
  } catch (const nlohmann::json::exception& e) {
    fail("bad-checkpoint", "--checkpoint", o.checkpoint, std::string("the file is not a checkpoint: ") + e.what(),
         "a file written by stabgeom verify --checkpoint, or a new path");
  }
  if (!j.is_object() || !j.contains("options") || !j.contains("done") || !j["done"].is_object())
    fail("bad-checkpoint", "--checkpoint", o.checkpoint, "the file is not a checkpoint",
         "a file written by stabgeom verify --checkpoint, or a new path");
  if (j["options"] != checkpoint_options(o))
    fail("bad-checkpoint", "--checkpoint", o.checkpoint,
         "the checkpoint was written with other options (" + j["options"].dump() + ")",
         "the same --seed, --budget and --method, or a new path");
  cp.done = j["done"];
  return cp;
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

int run_check(const CheckOptions& o, std::ostream& out) {
  const proofs::Claim& c = claim_named(o.id, "check");
  const proofs::Point p = proofs::parse_point(c, o.params, "--params");
  const proofs::Evaluation e = c.evaluate(p);
  ordered_json j{{"id", c.id}};
  j.update(evaluation_json(c, p, e));
  if (o.json) {
    out << j.dump(2) << '\n';
    return 0;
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
  return 0;
}

int run_verify(const VerifyOptions& o, std::ostream& out) {
  if (o.all == !o.ids.empty())
    fail("bad-usage", "verify", "", "give claim ids or --all, not both and not neither", "verify CLAIM... or verify --all");
  if (o.budget < 1 || o.budget > kMaxBudget)
    fail("bad-usage", "--budget", std::to_string(o.budget), "out of range", "1 <= N <= " + std::to_string(kMaxBudget));
  if (o.method != "search" && o.method != "random")
    fail("bad-usage", "--method", o.method, "no such method", "search (the default) or random");
  if (o.threads < 0 || o.threads > 256)
    fail("bad-usage", "--threads", std::to_string(o.threads), "out of range", "0 (all cores) <= N <= 256");
  if (!(o.seconds >= 0) || o.seconds > 1e6)
    fail("bad-usage", "--seconds", std::to_string(o.seconds), "out of range", "0 (no limit) <= S <= 1e6");
  g_interrupt = false;
  std::signal(SIGINT, on_interrupt);
  std::signal(SIGTERM, on_interrupt);
  std::vector<const proofs::Claim*> claims;
  if (o.all)
    for (const auto& c : proofs::catalogue()) claims.push_back(&c);
  for (const auto& id : o.ids) claims.push_back(&claim_named(id, "verify"));
  auto results = ordered_json::array();
  std::string text;
  Checkpoint cp = load_checkpoint(o);
  for (const proofs::Claim* c : claims) {
    if (cp.done.contains(c->id)) {
      results.push_back(cp.done[c->id]["json"]);
      text += cp.done[c->id]["text"].get<std::string>();
      continue;
    }
    proofs::Verdict v;
    if (g_interrupt) {
      v.id = c->id;
      v.verdict = "inconclusive";
      v.reason = "interrupted before this claim was judged";
      v.interrupted = true;
      v.seed = o.seed;
      v.budget = o.budget;
    } else if (o.method == "random") {
      v = proofs::verify_random(*c, {o.seed, o.budget});
    } else {
      v = proofs::verify_search(*c, {o.seed, o.budget, o.threads, o.seconds, &g_interrupt, !o.json});
    }
    std::string t = c->id + ": " + v.verdict + (v.strength.empty() ? "" : " (" + v.strength + ")") + "\n  " + v.reason + '\n';
    if (v.certificate) t += "  re-check: " + v.certificate->recheck + '\n';
    if (v.verdict == "refuted" && c->fails_where) t += "  fails: " + *c->fails_where + '\n';
    if (v.verdict == "refuted" && c->corrected_by) t += "  corrected form: " + *c->corrected_by + '\n';
    results.push_back(verdict_json(*c, v));
    text += t;
    // A claim cut short is not done: a resumed run judges it again.
    if (!o.checkpoint.empty() && !v.interrupted) {
      cp.done[c->id] = {{"json", results.back()}, {"text", t}};
      write_file(o.checkpoint, ordered_json{{"options", checkpoint_options(o)}, {"done", cp.done}}.dump(1) + "\n",
                 "--checkpoint");
    }
  }
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  if (o.json)
    out << ordered_json{{"seed", o.seed}, {"budget", o.budget}, {"method", o.method}, {"claims", results}}.dump(2) << '\n';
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
    sub->add_option("claim", o->id, "The claim's id (see `stabgeom list`)")->required();
    sub->add_option("--params", o->params, "name=value,... exact rationals, e.g. a2=60,a3=54")->required();
    sub->add_flag("--json", o->json, "Print JSON: hypothesis, conclusion, violated, detail, witnesses, formulas");
    sub->callback([o, &action] { action = [o](std::ostream& out) { return run_check(*o, out); }; });
  }
  {
    auto o = std::make_shared<VerifyOptions>();
    CLI::App* sub = app.add_subcommand("verify", "Judge claims: refuted (with certificate), confirmed or inconclusive");
    sub->add_option("claims", o->ids, "Claim ids");
    sub->add_flag("--all", o->all, "Every built-in claim");
    sub->add_option("--seed", o->seed, "Seed of the sampling")->capture_default_str();
    sub->add_option("--budget", o->budget, "Exact points per claim (and 20x as many margin evaluations)")
        ->capture_default_str();
    sub->add_option("--method", o->method, "search (random baseline, then NLopt) or random")->capture_default_str();
    sub->add_option("--threads", o->threads, "Search threads (0: all cores)")->capture_default_str();
    sub->add_option("--seconds", o->seconds, "Wall-clock limit per claim for the search (0: none)")->capture_default_str();
    sub->add_option("--checkpoint", o->checkpoint,
                    "Record each judged claim in FILE; a rerun with the same options resumes from it");
    sub->add_flag("--json", o->json, "Print JSON: seed, budget, and per claim id, verdict, strength, certificate, ...");
    sub->callback([o, &action] { action = [o](std::ostream& out) { return run_verify(*o, out); }; });
  }
}

}  // namespace stabgeom::cli
