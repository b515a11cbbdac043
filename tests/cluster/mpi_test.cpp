// stabgeom under mpirun: the same bytes as one process, for every number of ranks; a
// killed rank costs only the unfinished units (the checkpoint keeps the rest); SIGTERM
// to every rank (what Slurm's scancel does) stops cleanly; bad input is said once.
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <unistd.h>

#include "tests/support/run.hpp"
#include "tests/support/scratch.hpp"

namespace fs = std::filesystem;
using stabgeom::test::run;
using stabgeom::test::RunResult;
using stabgeom::test::Scratch;
using stabgeom::test::slurp;

namespace {

// A shell command in the scratch directory. Not "cd DIR && COMMAND": a COMMAND that starts
// with "X & ..." would run X in DIR and the rest where the test runs (the SIGTERM test
// then waited 60 s for a checkpoint in the wrong directory).
RunResult sh(const Scratch& s, const std::string& command) {
  return run("/bin/sh", {"-c", "cd '" + s.dir.string() + "' || exit 2; " + command});
}

const std::string kExe = std::string("'") + STABGEOM_EXE + "'";

// `stabgeom ARGS` under mpirun with n ranks (0: without mpirun, one plain process).
std::string with_ranks(int n, const std::string& args, const std::string& env = "") {
  if (n == 0) return env + " " + kExe + " " + args;
  const std::string root = ::geteuid() == 0 ? " --allow-run-as-root" : "";
  std::string exports;
  for (const char* v : {"STABGEOM_FAULT", "STABGEOM_FAULT_RANK"})
    if (env.find(v) != std::string::npos) exports += std::string(" -x ") + v;
  return env + " '" + MPIEXEC + "'" + root + " --oversubscribe" + exports + " -n " + std::to_string(n) + " " + kExe + " " + args;
}

// A report's files without what may differ between runs (the run record, the JUnit
// times, the HTML lines marked data-volatile), as tools/check-report.sh compares them.
std::string stable_report(const std::string& dir) {
  std::string all;
  std::vector<fs::path> files;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file() && e.path().filename() != "run.json" && e.path().filename() != "junit.xml") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  for (const auto& f : files) {
    all += "== " + fs::relative(f, dir).string() + "\n";
    std::istringstream in(slurp(f.string()));
    for (std::string line; std::getline(in, line);)
      if (line.find("data-volatile") == std::string::npos) all += line + "\n";
  }
  return all;
}

// prove's output says how long each solver took (its "seconds" fields, and "(0.06 s)" in
// its reasons): the one thing that differs between two runs, with or without mpirun.
std::string without_times(std::string s) {
  s = std::regex_replace(s, std::regex(R"("seconds": [0-9.e+-]+)"), "\"seconds\": T");
  return std::regex_replace(s, std::regex(R"([0-9]+\.[0-9]+ s\b)"), "T s");
}

// A resumed run's output without the lines that mark a verdict as read from the checkpoint
// (the one thing a resume adds to the bytes of an uninterrupted run).
std::string without_resumed(const std::string& s) {
  std::string out;
  std::istringstream in(s);
  for (std::string line; std::getline(in, line);)
    if (line.find("resumed from the checkpoint") == std::string::npos) out += line + "\n";
  return out;
}

// Built-in claims (data claims in parts, C++ claims, a refuted one) and two claim files:
// eight units of a few hundred milliseconds at this budget.
const std::string kVerify = std::string("verify nik23.stodola nik22.n5.mu2 nik22.lemma3 nik23.stodola.corrected ") +
                            "nik22.n4.lemma1 nik23.kuznetsov-nikolaev --claims '" + STABGEOM_EXAMPLES +
                            "/routh_hurwitz_wrong.toml' '" + STABGEOM_EXAMPLES + "/midpoint_n3.toml' --budget 20";

}  // namespace

TEST_CASE("verify prints the same bytes, and writes the same report, for 1, 2, 3 and 5 ranks as one plain process", "[mpi]") {
  Scratch s("mpi_verify");
  const RunResult plain = sh(s, with_ranks(0, kVerify + " --json --out plain"));
  REQUIRE(plain.exit_code == 0);
  REQUIRE(nlohmann::json::parse(plain.out)["claims"].size() == 8);
  const std::string report = stable_report(s / "plain");
  for (const int n : {1, 2, 3, 5}) {
    INFO(n << " ranks");
    const std::string dir = "r" + std::to_string(n);
    const RunResult r = sh(s, with_ranks(n, kVerify + " --json --out " + dir));
    REQUIRE(r.exit_code == 0);
    CHECK(r.out == plain.out);
    CHECK(stable_report(s / dir) == report);
  }
  // The text output too (only rank 0 prints: one copy).
  const RunResult text0 = sh(s, with_ranks(0, kVerify));
  const RunResult text3 = sh(s, with_ranks(3, kVerify));
  CHECK(text3.exit_code == 0);
  CHECK(text3.out == text0.out);
}

TEST_CASE("prove and check FILE... print the same bytes and exit codes under mpirun", "[mpi]") {
  Scratch s("mpi_prove");
  const std::string files = std::string("'") + STABGEOM_EXAMPLES + "/routh_hurwitz_n3.toml' '" + STABGEOM_EXAMPLES +
                            "/midpoint_n3.toml' '" + STABGEOM_EXAMPLES + "/routh_hurwitz_wrong.toml'";
  // Every back-end: each prover of each part is a unit of its own (20 units), QEPCAD B
  // waits for Z3's answers (and is not asked where Z3 has a model: midpoint_n3), and each
  // part's verdict waits for its provers.
  const std::string prove = "prove " + files + " --timeout 20 --json";
  const RunResult plain = sh(s, with_ranks(0, prove + " --out plain"));
  REQUIRE(plain.exit_code == 0);
  CHECK(plain.out.find("agreed: qepcad B") != std::string::npos);
  for (const int n : {2, 5}) {
    INFO(n << " ranks");
    const std::string dir = "ranks" + std::to_string(n);
    const RunResult r = sh(s, with_ranks(n, prove + " --out " + dir));
    REQUIRE(r.exit_code == 0);
    CHECK(without_times(r.out) == without_times(plain.out));
    CHECK(without_times(stable_report(s / dir)) == without_times(stable_report(s / "plain")));
  }
  CHECK(fs::exists(s / "ranks2/claims"));

  // check FILE...: the exit code is the merged one (an expectation not met is 1).
  const std::string check = "check " + files + " --budget 20";
  const RunResult c0 = sh(s, with_ranks(0, check));
  const RunResult c2 = sh(s, with_ranks(2, check));
  CHECK(c2.out == c0.out);
  CHECK(c2.exit_code == c0.exit_code);
}

TEST_CASE("a rank killed mid-run loses only its unit: the resumed run prints the bytes of an uninterrupted one", "[mpi]") {
  Scratch s("mpi_kill");
  const RunResult plain = sh(s, with_ranks(0, kVerify));
  REQUIRE(plain.exit_code == 0);
  // Rank 2 kills itself (SIGKILL) as it starts judging its second claim or part: mpirun
  // ends the job. The ranks take units as they come, so rank 2 may judge only one in a run
  // (measured: 2 runs in 10 on an idle machine, which then end with exit 0 and every claim
  // done); it then dies at its first, in a run where it judges one.
  RunResult killed;
  for (const char* at : {"2", "1", "1", "1"}) {
    fs::remove(s / "cp.json");
    killed = sh(s, with_ranks(3, kVerify + " --checkpoint cp.json",
                              std::string("STABGEOM_FAULT=claim-judging:") + at + " STABGEOM_FAULT_RANK=2"));
    if (killed.exit_code != 0) break;
  }
  CHECK(killed.exit_code != 0);
  REQUIRE(fs::exists(s / "cp.json"));
  const auto done = nlohmann::json::parse(slurp(s / "cp.json"))["done"];
  CHECK(done.size() < 8);  // the claim of the unit rank 2 died in is not done
  // Claims whose units were all finished before the kill (usually 7): the resume below
  // skips them. None, if rank 2 died first; the resume is then a whole run.
  if (done.empty()) WARN("rank 2 died before any claim was finished");
  const RunResult resumed = sh(s, with_ranks(3, kVerify + " --checkpoint cp.json"));
  CHECK(resumed.exit_code == 0);
  CHECK(without_resumed(resumed.out) == plain.out);
  CHECK(nlohmann::json::parse(slurp(s / "cp.json"))["done"].size() == 8);
  // The checkpoint of a cluster run is an ordinary one: a plain process resumes from it.
  const RunResult alone = sh(s, with_ranks(0, kVerify + " --checkpoint cp.json"));
  CHECK(without_resumed(alone.out) == plain.out);
}

TEST_CASE("SIGTERM to every rank, as a scheduler sends it, stops cleanly with whole output and a usable checkpoint", "[mpi]") {
  Scratch s("mpi_term");
  // A slow claim (expected longest: rank 0 takes it first) and a one-point one; once the
  // fast one is in the checkpoint, every rank gets SIGTERM.
  const std::string args = "verify nik22.lemma3 gk23.radial.time-constant --budget 100000 --checkpoint cp.json";
  const RunResult r = sh(s, with_ranks(2, args) + " & pid=$!; i=0; while [ ! -s cp.json ] && [ $i -lt 600 ]; do sleep 0.1; i=$((i+1)); done; " +
                                "pkill -TERM -P $pid; wait $pid");
  CHECK(r.exit_code == 143);  // stopped by SIGTERM (docs/errors.md), the verdicts so far printed
  CHECK(r.out.find("gk23.radial.time-constant: ") != std::string::npos);
  CHECK(r.out.find("nik22.lemma3: ") != std::string::npos);
  CHECK(r.out.find("interrupted") != std::string::npos);
  const auto done = nlohmann::json::parse(slurp(s / "cp.json"))["done"];
  CHECK(done.contains("gk23.radial.time-constant"));
  CHECK(!done.contains("nik22.lemma3"));  // cut short: judged again on resume
}

TEST_CASE("bad input under mpirun is said once, by rank 0, with exit 2 and nothing on stdout", "[mpi]") {
  Scratch s("mpi_bad");
  std::ofstream(s / "bad.toml") << "id = \"x\"\n[claim\n";
  const RunResult r = sh(s, with_ranks(3, "check bad.toml"));
  CHECK(r.exit_code == 2);
  CHECK(r.out.empty());
  const std::string marker = "[bad-claim-file]";
  REQUIRE(r.err.find(marker) != std::string::npos);
  CHECK(r.err.find(marker) == r.err.rfind(marker));  // one message, not one per rank
  // A command that does not share out work runs on rank 0 alone: one answer.
  const RunResult h = sh(s, with_ranks(2, "hurwitz 1 3 3 1"));
  CHECK(h.exit_code == 0);
  CHECK(h.out == sh(s, with_ranks(0, "hurwitz 1 3 3 1")).out);
}
