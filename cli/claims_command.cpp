// stabgeom list [--json]
// stabgeom check CLAIM --params name=value,... [--expect holds|violated] [--json]
// stabgeom check FILE... [--expect confirmed|refuted|inconclusive] [--seed S] [--budget N] [--no-prove]
//                [--prove-effort N] [--json]   (claim files)
// stabgeom verify CLAIM... | --all [--seed S] [--budget N] [--prove | --no-prove] [--out DIR] [--json]
// stabgeom prove CLAIM|FILE... | --all [--timeout S] [--prove-effort N] [--backend z3|qepcad|all] [--json] [--out DIR]
//
// The face of the claim commands: options, what is judged, and printing. The run itself
// (units, sampling, provers, checkpoint, MPI) is run::execute's.
#include <nlohmann/json.hpp>

#include <algorithm>
#include <atomic>
#include <csignal>
#include <filesystem>
#include <iostream>
#include <optional>
#include <ostream>

#include <dlfcn.h>
#include <sys/stat.h>

#include "cli/commands.hpp"
#include "geom/error.hpp"
#include "geom/stop.hpp"
#include "proofs/claim.hpp"
#include "proofs/claim_file.hpp"
#include "proofs/verdict_json.hpp"
#include "reports/escape.hpp"
#include "reports/output.hpp"
#include "reports/report.hpp"
#include "reports/text.hpp"
#include "run/cluster.hpp"
#include "run/execute.hpp"

namespace stabgeom::cli {
namespace {

using proofs::Json;
namespace cluster = run::cluster;

const proofs::Claim& claim_named(const std::string& id, const std::string& place) {
  if (const proofs::Claim* c = proofs::find_claim(id)) return *c;
  fail("unknown-claim", place, id, "no such claim in the catalogue", "an id from `stabgeom list`");
}

// What --expect of check --params asks: that the point violates the claim, or that it holds.
enum class Expect { holds, violated };

struct CheckOptions {
  std::vector<std::string> targets;  // a built-in claim id (with --params) or claim files
  std::string params;
  std::uint64_t seed = 1;
  long budget = 200;
  int threads = 0;
  double seconds = 0;  // --seconds: per claim, for the search (as verify's)
  std::string expect;  // "", "holds" or "violated" as typed; parsed by expectation()
  bool json = false;
  bool no_prove = false;   // --no-prove: the sampling verdicts alone
  long effort = run::kDefaultEffort;
  double timeout = run::kDefaultCap;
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
  std::string out;         // report directory
  bool out_given = false;  // --out was given (an empty one is refused, not ignored)
  bool checkpoint_given = false;  // the same for --checkpoint
  std::vector<std::string> claim_files;  // --claims
  bool prove = false;      // --prove: the whole portfolio, live (else z3 under --prove-effort)
  bool no_prove = false;   // --no-prove: the sampling verdicts alone
  long effort = run::kDefaultEffort;
  bool effort_given = false;
  double timeout = run::kDefaultCap;
  bool timeout_given = false;
  std::string store;       // --store DIR: the proof store whose proofs count; empty: the built-in one
  bool no_store = false;   // --no-store
};

// The proof store verify reads by default: for an installed stabgeom, the proofs report
// installed with it (PREFIX/share/stabgeom/proofs), found from the file this code was
// loaded from: PREFIX/bin/stabgeom, or the Python module's
// PREFIX/lib/python3/dist-packages/stabgeom/_core*.so, up to four directories above it; for
// a build tree, the committed proofs report of the checkout it was built from, named in
// commands as the checkout names it.
struct BuiltinStore {
  std::string path, shown;
};

BuiltinStore builtin_store() {
  Dl_info info;
  std::error_code ec;
  if (::dladdr(reinterpret_cast<const void*>(&builtin_store), &info) != 0 && info.dli_fname) {
    std::filesystem::path dir = std::filesystem::canonical(info.dli_fname, ec).parent_path();
    for (int up = 1; !ec && up <= 4 && dir != dir.root_path(); ++up) {
      dir = dir.parent_path();
      const std::filesystem::path installed = dir / "share" / "stabgeom" / "proofs";
      std::error_code missing;  // a missing file here is the usual case, not an error
      if (std::filesystem::is_regular_file(installed / "store.json", missing)) return {installed.string(), installed.string()};
    }
  }
  return {STABGEOM_PROOF_STORE, "reports/generated/proofs"};
}

std::shared_ptr<const proofs::ProofStore> store_for(const VerifyOptions& o) {
  if (o.no_store) {
    if (!o.store.empty()) fail("bad-usage", "--no-store", o.store, "--store and --no-store together", "one of them");
    return nullptr;
  }
  if (!o.store.empty()) return std::make_shared<proofs::ProofStore>(proofs::ProofStore::load(o.store, o.store, "--store"));
  const BuiltinStore builtin = builtin_store();
  struct stat st;
  if (::stat((builtin.path + "/store.json").c_str(), &st) != 0) return nullptr;  // not beside this build
  return std::make_shared<proofs::ProofStore>(proofs::ProofStore::load(builtin.path, builtin.shown, "the built-in store"));
}

struct ProveCommandOptions {
  std::vector<std::string> targets;  // claim ids or claim files
  bool all = false;                  // every built-in claim
  double timeout = 20;
  long effort = 0;                   // --prove-effort: z3's rlimit; 0: the timeout alone
  std::string backend = "all";
  std::uint64_t seed = 1;
  long budget = 200;
  int threads = 0;
  bool json = false;
  std::string out;
  bool out_given = false;
};

// What check FILE... and verify ask the decision procedures (run::RunOptions::Proving),
// checked: --no-prove and --prove do not go together.
void set_proving(run::RunOptions& ro, bool full, bool none, long effort, double timeout) {
  if (full && none) fail("bad-usage", "--no-prove", "--prove", "--prove and --no-prove together", "one of them");
  run::check_effort(effort);
  if (!none) proofs::check_timeout(timeout, "--timeout", run::seconds_text(timeout));
  ro.proving = none ? run::RunOptions::Proving::none : full ? run::RunOptions::Proving::full : run::RunOptions::Proving::effort;
  ro.prover.rlimit = effort, ro.prover.timeout = timeout;
  if (ro.proving == run::RunOptions::Proving::effort) ro.prover.backend = proofs::Backend::z3;  // deterministic: no QEPCAD B
}

// SIGINT / SIGTERM stop a run cleanly: the verdicts keep what was found, long exact work
// stops where it polls (geom/stop.hpp), and the exit code is 128 + the signal.
std::atomic<bool> g_interrupt{false};
extern "C" void on_interrupt(int sig) {
  if (g_interrupt) {  // a second signal: at once
    std::signal(sig, SIG_DFL);
    std::raise(sig);
    return;
  }
  g_interrupt = true;
  request_stop(sig);
}

// After a run a signal stopped: the output says so on stderr, and the exit code.
int stopped_exit(const std::string& out_dir, bool resumable = true) {
  const int sig = stop_signal();
  std::cerr << "stabgeom: stopped by " << (sig == SIGINT ? "SIGINT" : sig == SIGTERM ? "SIGTERM" : "a signal")
            << (out_dir.empty() ? std::string() : "; the report in " + reports::one_line(out_dir) + " was not replaced")
            << (resumable ? " (a --checkpoint resumes the run)" : "") << "\n";
  return 128 + (sig > 0 ? sig : SIGTERM);
}

// Catches SIGINT and SIGTERM for the duration of a run. Under mpirun the handlers stay
// after it: a rank whose work is done waits for the others, and a scheduler's SIGTERM
// must not kill it there.
class Interruptible {
 public:
  Interruptible() {
    g_interrupt = stop_requested();
    previous_int_ = std::signal(SIGINT, on_interrupt);
    previous_term_ = std::signal(SIGTERM, on_interrupt);
  }
  ~Interruptible() {
    if (cluster::size() == 1) std::signal(SIGINT, previous_int_), std::signal(SIGTERM, previous_term_);
  }
  Interruptible(const Interruptible&) = delete;
  Interruptible& operator=(const Interruptible&) = delete;

 private:
  void (*previous_int_)(int) = SIG_DFL;
  void (*previous_term_)(int) = SIG_DFL;
};

std::optional<Expect> expectation(const std::string& typed) {
  if (typed.empty()) return std::nullopt;
  if (typed == "holds") return Expect::holds;
  if (typed == "violated") return Expect::violated;
  fail("bad-usage", "--expect", typed, "no such expectation", "holds or violated");
}

int run_list(bool json, std::ostream& out) {
  if (json) {
    auto a = Json::array();
    for (const auto& c : proofs::catalogue()) a.push_back(proofs::claim_json(c));
    out << a.dump(2) << '\n';
    return 0;
  }
  for (const auto& c : proofs::catalogue()) out << c.id << "  " << c.statement << '\n';
  return 0;
}

// The report of a finished run, and the verdicts as JSON objects and as text.
void write_outputs(const run::Result& r, const std::string& out_dir, Json& results, std::string& text) {
  std::vector<reports::ReportEntry> entries;
  for (std::size_t k = 0; k < r.verdicts.size(); ++k) {
    const run::Rebuilt& v = r.verdicts[k];
    results.push_back(proofs::to_json(*v.claim, v.verdict));
    text += reports::verdict_text(*v.claim, v.verdict);
    if (!out_dir.empty()) entries.push_back({v.claim, v.verdict, v.seconds, r.files[k], r.stored[k]});
  }
  if (!out_dir.empty()) reports::write_report(out_dir, entries, r.record, "--out");
}

// check FILE...: every claim file judged by the same search and certification as the
// built-in claims; the exit code says whether each verdict matched its file's `expect`:
// 0 all did, 1 one did not, 3 one was inconclusive (3 outranks 1).
int run_check_files(const CheckOptions& o, std::ostream& out) {
  std::vector<proofs::FileClaim> files;
  run::Job job;
  job.kind = run::Kind::check_files;
  // --expect VERDICT: every file's verdict is expected to be that one, whatever the files
  // say (a user's CI: `stabgeom check lemma.toml --expect confirmed`).
  std::optional<proofs::Outcome> expect_all;
  cluster::agree_setup([&] {
    if (!o.expect.empty()) {
      expect_all = proofs::outcome_named(o.expect);
      if (!expect_all)
        fail("bad-usage", "--expect", o.expect, "no such verdict for claim files",
             "confirmed, refuted or inconclusive (holds and violated are for --params)");
    }
    run::check_budget(o.budget);
    run::check_seconds(o.seconds);
    set_proving(job.options, false, o.no_prove, o.effort, o.timeout);
    files = proofs::load_claim_files(o.targets);  // all or nothing: bad input runs nothing
  });
  for (const auto& f : files) job.items.push_back({&f.claim, &f});
  job.options.seed = o.seed, job.options.budget = o.budget, job.options.threads = o.threads;
  job.options.seconds = o.seconds;
  run::Result r;
  {
    Interruptible stop;
    r = run::execute(job, nullptr, &g_interrupt);
  }
  if (!r.coordinator) return 0;
  int code = 0;
  auto results = Json::array();
  std::string text;
  for (std::size_t k = 0; k < files.size(); ++k) {
    const proofs::FileClaim& f = files[k];
    const proofs::Verdict& v = r.verdicts[k].verdict;
    Json j = proofs::to_json(*r.verdicts[k].claim, v);
    j["file"] = f.path;
    std::string status = "no expectation";
    const std::optional<proofs::Outcome> expected_verdict = expect_all ? expect_all : f.expect;
    if (expected_verdict) {
      const std::string expected(proofs::to_string(*expected_verdict));
      j["expected"] = expected;
      j["matched"] = v.verdict == *expected_verdict;
      if (v.verdict == *expected_verdict) status = "as expected";
      else if (v.verdict == proofs::Outcome::inconclusive) status = "INCONCLUSIVE, expected " + expected, code = 3;
      else status = "NOT as expected (" + expected + ")", code = code == 3 ? 3 : 1;
    }
    text += reports::file_verdict_text(f.path, f.claim, v, status);
    results.push_back(j);
  }
  if (o.json) out << Json{{"seed", o.seed}, {"budget", o.budget}, {"claims", results}}.dump(2) << '\n';
  else out << text;
  return stop_requested() ? stopped_exit("", false) : code;
}

// check CLAIM --params: one exact evaluation. Exit codes with --expect (for users' CI):
// 0 it matched, 1 it did not, 3 the evaluation could not decide what it needs.
int run_check(const CheckOptions& o, std::ostream& out) {
  const proofs::Claim* builtin = o.targets.size() == 1 ? proofs::find_claim(o.targets[0]) : nullptr;
  // A built-in claim whose parameters are all fixed has one point: no --params needed.
  const bool one_point = builtin && proofs::is_one_point(builtin->parameters);
  if (o.params.empty() && !one_point) {
    if (builtin)
      fail("bad-usage", "check", o.targets[0], "a built-in claim is evaluated at a point",
           "check " + o.targets[0] + " --params name=value,... (see stabgeom list --json for its parameters)");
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
  const std::optional<Expect> expect = expectation(o.expect);
  const proofs::Point p = proofs::parse_point(c, o.params, "--params");
  const proofs::Evaluation e = c.evaluate(p);
  const bool decided = e.hypothesis == proofs::Truth::no ||
                       (e.hypothesis == proofs::Truth::yes && e.conclusion != proofs::Truth::unknown);
  const int code = !expect ? 0 : !decided ? 3 : e.violated() == (*expect == Expect::violated) ? 0 : 1;
  Json j{{"id", c.id}};
  j.update(proofs::evaluation_json(c, p, e));
  if (expect) {
    j["expected"] = o.expect;
    j["matched"] = code == 0;
  }
  if (o.json) {
    out << j.dump(2) << '\n';
    return code;
  }
  out << reports::evaluation_text(c, p, e);
  if (expect)
    out << "  expected: " << o.expect << " => "
        << (code == 0 ? "matched" : code == 1 ? "NOT matched" : "undecided (inconclusive)") << '\n';
  return code;
}


// --checkpoint FILE: a path that can be written (file_target: its directory exists and is
// writable, it is no directory, device or FIFO; a link is written through), and not inside
// the --out directory, whose swap would delete it.
void check_checkpoint_path(const VerifyOptions& o) {
  const std::string target = reports::file_target(o.checkpoint, "--checkpoint");
  if (!o.out_given) return;
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path out = fs::weakly_canonical(fs::absolute(reports::check_report_dir(o.out, "--out")), ec);
  const fs::path file = fs::weakly_canonical(fs::absolute(target), ec);
  const auto [a, b] = std::mismatch(out.begin(), out.end(), file.begin(), file.end());
  if (a == out.end())
    fail("bad-usage", "--checkpoint", o.checkpoint, "it is inside the --out directory " + o.out + ", which the report replaces",
         "a checkpoint path outside the report directory");
}

int run_verify(const VerifyOptions& o, std::ostream& out) {
  std::optional<std::vector<proofs::FileClaim>> files;
  run::Job job;
  job.kind = run::Kind::verify;
  run::RunOptions& ro = job.options;
  cluster::agree_setup([&] {
    if ((o.all && !o.ids.empty()) || (!o.all && o.ids.empty() && o.claim_files.empty()))
      fail("bad-usage", "verify", "", "give claim ids or --all, not both and not neither",
           "verify CLAIM..., verify --all, or verify --claims FILE...");
    run::check_budget(o.budget);
    const std::optional<proofs::Method> method = proofs::method_named(o.method);
    if (!method || *method == proofs::Method::prove)
      fail("bad-usage", "--method", o.method, "no such method", "search (the default) or random");
    run::check_threads(o.threads);
    run::check_seconds(o.seconds);
    // --prove: the whole portfolio, bounded by the timeout (prove's 20 s unless given), and
    // by an effort only where one is given.
    set_proving(ro, o.prove, o.no_prove, o.effort, o.prove && !o.timeout_given ? 20 : o.timeout);
    if (o.prove && !o.effort_given) ro.prover.rlimit = 0;
    // --out and --checkpoint are checked before any claim is judged: a refusal costs nothing.
    if (o.out_given && cluster::rank() == 0) reports::check_report_dir(o.out, "--out");
    if (o.checkpoint_given && cluster::rank() == 0) check_checkpoint_path(o);
    // What is judged: built-in claims, then claim files (each judged in its parts).
    if (o.all)
      for (const auto& c : proofs::catalogue()) job.items.push_back({&c, c.parts.get()});
    for (const auto& id : o.ids) {
      const proofs::Claim& c = claim_named(id, "verify");
      job.items.push_back({&c, c.parts.get()});
    }
    files = proofs::load_claim_files(o.claim_files);  // bad files: nothing runs
    for (const auto& f : *files) job.items.push_back({&f.claim, &f});
    ro.seed = o.seed, ro.budget = o.budget, ro.method = *method, ro.threads = o.threads, ro.seconds = o.seconds;
    ro.progress = !o.json;
    ro.store = store_for(o);
  });
  std::optional<run::Checkpoint> checkpoint;
  if (o.checkpoint_given) checkpoint.emplace(o.checkpoint, ro);
  run::Result r;
  {
    Interruptible stop;
    r = run::execute(job, checkpoint ? &*checkpoint : nullptr, &g_interrupt);
  }
  if (!r.coordinator) return stop_requested() ? 128 + std::max(stop_signal(), 0) : 0;
  auto results = Json::array();
  std::string text;
  // A stopped run keeps the previous complete report: --out is written by whole runs only.
  const bool stopped = stop_requested();
  write_outputs(r, stopped ? std::string() : o.out, results, text);
  if (o.json)
    out << Json{{"seed", o.seed}, {"budget", o.budget}, {"method", o.method}, {"claims", results}}.dump(2) << '\n';
  else out << text;
  return stopped ? stopped_exit(o.out_given ? o.out : std::string()) : 0;
}

// prove: every part of each claim stated in the claim language goes to the decision
// procedure; a C++ claim has no formula to encode and keeps its sampling verdict.
int run_prove(const ProveCommandOptions& o, std::ostream& out) {
  std::vector<proofs::FileClaim> files;
  run::Job job;
  job.kind = run::Kind::prove;
  cluster::agree_setup([&] {
    if (o.all == !o.targets.empty())
      fail("bad-usage", "prove", "", "give claim ids or files, or --all; not both and not neither",
           "prove CLAIM|FILE... or prove --all");
    run::check_budget(o.budget);
    proofs::check_timeout(o.timeout, "--timeout", run::seconds_text(o.timeout));
    if (o.effort != 0) run::check_effort(o.effort);
    const std::optional<proofs::Backend> backend = proofs::backend_named(o.backend);
    if (!backend) fail("bad-usage", "--backend", o.backend, "no such back-end", proofs::backend_usage());
    job.options.prover.backend = *backend;
    if (o.out_given && cluster::rank() == 0) reports::check_report_dir(o.out, "--out");  // before any claim is judged
    std::vector<std::string> file_paths;
    for (const auto& t : o.targets)
      if (!proofs::find_claim(t)) file_paths.push_back(t);
    files = proofs::load_claim_files(file_paths);  // bad input: nothing runs
    if (o.all)
      for (const auto& c : proofs::catalogue()) job.items.push_back({&c, c.parts.get()});
    std::size_t next_file = 0;
    for (const auto& t : o.targets) {
      if (const proofs::Claim* c = proofs::find_claim(t)) job.items.push_back({c, c->parts.get()});
      else job.items.push_back({&files[next_file].claim, &files[next_file]}), ++next_file;
    }
    // prove proves its parts live; a claim that cites others (uses) reads their proofs in the
    // built-in store where this run does not judge them.
    if (std::any_of(job.items.begin(), job.items.end(), [](const run::Item& i) { return i.file && !i.file->uses.empty(); }))
      job.options.store = store_for(VerifyOptions{});
  });
  job.options.seed = o.seed, job.options.budget = o.budget, job.options.threads = o.threads;
  job.options.prover.timeout = o.timeout;
  job.options.prover.rlimit = o.effort;
  run::Result r;
  {
    Interruptible stop;  // a stop also ends a solver: z3 interrupted, QEPCAD B's group killed
    r = run::execute(job, nullptr, &g_interrupt);
  }
  if (!r.coordinator) return 0;
  auto results = Json::array();
  std::string text;
  const bool stopped = stop_requested();
  write_outputs(r, stopped ? std::string() : o.out, results, text);
  if (o.json)
    out << Json{{"timeout", o.timeout}, {"backend", o.backend}, {"seed", o.seed}, {"budget", o.budget}, {"claims", results}}.dump(2)
        << '\n';
  else out << text;
  return stopped ? stopped_exit(o.out_given ? o.out : std::string(), false) : 0;
}

}  // namespace

void add_claims_commands(CLI::App& app, Action& action) {
  {
    auto json = std::make_shared<bool>(false);
    CLI::App* sub = app.add_subcommand("list", "The built-in claims: id, source, statement");
    sub->add_flag("--json", *json, "Print JSON: a list of claims with id, source, statement, parameters, ...");
    sub->callback([json, &action] { action = [json](std::ostream& out) { return run_list(*json, out); }; });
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
    sub->add_option("--seconds", o->seconds, "Claim files: wall-clock limit per claim for the search (0: none)")
        ->capture_default_str();
    sub->add_option("--expect", o->expect,
                    "With --params: holds or violated; with claim files: confirmed, refuted or inconclusive (instead of "
                    "the files' expect). Exit 0 when it matches, 1 when not, 3 when undecided");
    sub->add_flag("--no-prove", o->no_prove, "Claim files: no decision procedure, the sampling verdicts alone");
    sub->add_option("--prove-effort", o->effort, "Claim files: z3's deterministic resource limit (rlimit) per encoding and part")
        ->capture_default_str();
    sub->add_option("--timeout", o->timeout, "Claim files: a time cap per encoding and part: seconds of the solver's CPU time, and 4x (at least +30 s) of wall-clock time (the output says where it cut)")
        ->capture_default_str();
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
    CLI::Option* checkpoint_option = sub->add_option(
        "--checkpoint", o->checkpoint, "Record each judged claim in FILE; a rerun with the same options resumes from it");
    sub->add_option("--claims", o->claim_files, "Claim files (TOML) to judge beside the built-in claims");
    sub->add_flag("--prove", o->prove, "The whole portfolio (z3, QEPCAD B), live, bounded by --timeout (see prove)");
    sub->add_flag("--no-prove", o->no_prove, "No decision procedure: the sampling verdicts (and stored proofs) alone");
    CLI::Option* effort_option =
        sub->add_option("--prove-effort", o->effort, "z3's deterministic resource limit (rlimit) per encoding and part")
            ->capture_default_str();
    CLI::Option* timeout_option =
        sub->add_option("--timeout", o->timeout, "A time cap per encoding and part: seconds of the solver's CPU time, and 4x (at least +30 s) of wall-clock time (the output says where it cut; --prove: 20)")
            ->capture_default_str();
    sub->add_option("--store", o->store, "The proof store whose proofs count (a prove --out directory); default: the built-in one");
    sub->add_flag("--no-store", o->no_store, "Count no stored proof: the sampling verdicts alone");
    CLI::Option* out_option = sub->add_option(
        "--out", o->out,
        "Write the report to DIR (new, empty, or a stabgeom report): index.html, report.json, claims/ID.md, junit.xml, run.json");
    sub->add_flag("--json", o->json, "Print JSON: seed, budget, and per claim id, verdict, strength, certificate, ...");
    sub->callback([o, out_option, effort_option, timeout_option, checkpoint_option, &action] {
      o->out_given = out_option->count() > 0;
      o->checkpoint_given = checkpoint_option->count() > 0;
      o->effort_given = effort_option->count() > 0;
      o->timeout_given = timeout_option->count() > 0;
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
    sub->add_option("--prove-effort", o->effort, "Also z3's deterministic resource limit (rlimit) per encoding and part (0: none)")
        ->capture_default_str();
    sub->add_option("--backend", o->backend, proofs::backend_usage() + " (all: each proof re-checked by the others)")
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
