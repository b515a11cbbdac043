// The fault suite: what a fault-injection pass found, reproduced, with the behaviour that
// replaced it pinned. Each case runs the stabgeom executable in a directory of its own.
//  - --out DIR: refused before any claim is judged unless DIR is new, empty or a report;
//    a user's DIR.tmp / DIR.old untouched; trailing slashes; an empty path;
//  - kills at injected points (STABGEOM_FAULT) and concurrent runs: DIR always holds a
//    whole report, the old one or the new one;
//  - checkpoints: a flipped verdict, one changed byte, a null field, an unreadable path;
//  - claim files that are /dev/zero, a FIFO or a directory; seeds out of range.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <nlohmann/json.hpp>
#include <sys/stat.h>

#include "tests/support/run.hpp"
#include "tests/support/scratch.hpp"
#include "tests/support/seed.hpp"

namespace fs = std::filesystem;
using stabgeom::test::run;
using stabgeom::test::RunResult;
using stabgeom::test::Scratch;
using stabgeom::test::slurp;
using stabgeom::test::spit;

namespace {

// stabgeom with `args`, in `cwd`, with the environment variable STABGEOM_FAULT set if given.
RunResult cli(const Scratch& s, const std::string& args, const std::string& fault = "") {
  const std::string env = fault.empty() ? "" : "STABGEOM_FAULT=" + fault + " ";
  return run("/bin/sh", {"-c", "cd '" + s.dir.string() + "' && " + env + "exec '" + STABGEOM_EXE + "' " + args});
}

// A whole report: the marker, and a report.json that parses and names `claims` claims.
bool whole_report(const std::string& dir, std::size_t claims) {
  if (!fs::exists(dir + "/.stabgeom-report") || !fs::exists(dir + "/index.html")) return false;
  try {
    const auto j = nlohmann::json::parse(slurp(dir + "/report.json"));
    return j["claims"].size() == claims;
  } catch (const std::exception&) {
    return false;
  }
}

// Nothing left beside the target but what the test made.
std::size_t temporaries(const Scratch& s) {
  std::size_t n = 0;
  for (const auto& e : fs::directory_iterator(s.dir))
    if (e.path().filename().string().find(".stabgeom-") != std::string::npos) ++n;
  return n;
}

const std::string kClaim = "verify nik23.stodola --budget 20";     // a fast, refuted data claim
const std::string kTwo = "verify nik23.stodola nik22.n5.mu2 --budget 20";

}  // namespace

TEST_CASE("a report directory (--out) refuses anything but a new, empty or report directory, before judging", "[faults]") {
  Scratch s("faults_out_refusals");
  spit(s / "file", "a user's file\n");
  fs::create_directories(s / "mine");
  spit(s / "mine/notes.txt", "a user's notes\n");
  fs::create_directories(s / "locked");
  fs::permissions(s / "locked", fs::perms::owner_read | fs::perms::owner_exec);
  fs::create_symlink(s / "mine", s / "link");
  for (const std::string target : {"file", "mine", "mine/", "locked", "link"}) {
    INFO(target);
    // The fault point "claim-judging" kills the run once a claim is about to be judged: a
    // refusal with exit 2 shows that the check came first.
    const auto r = cli(s, kClaim + " --out " + target, "claim-judging");
    CHECK(r.exit_code == 2);
    CHECK(r.out.empty());
    CHECK(r.err.find("[cannot-write]") != std::string::npos);
  }
  CHECK(slurp(s / "file") == "a user's file\n");
  CHECK(slurp(s / "mine/notes.txt") == "a user's notes\n");
  CHECK(fs::is_symlink(s / "link"));
  const auto empty = cli(s, kClaim + " --out ''");
  CHECK(empty.exit_code == 2);
  CHECK(empty.err.find("--out: an empty path") != std::string::npos);
  CHECK(temporaries(s) == 0);
  // prove checks it as early.
  CHECK(cli(s, "prove nik23.stodola --out mine", "claim-judging").exit_code == 2);
}

TEST_CASE("a report directory (--out) never touches a user's DIR.tmp or DIR.old, and takes a trailing slash", "[faults]") {
  Scratch s("faults_out_neighbours");
  fs::create_directories(s / "rep.tmp");
  fs::create_directories(s / "rep.old");
  spit(s / "rep.tmp/keep", "1");
  spit(s / "rep.old/keep", "2");
  REQUIRE(cli(s, kClaim + " --out rep/").exit_code == 0);
  CHECK(whole_report(s / "rep", 1));
  REQUIRE(cli(s, kTwo + " --out rep//").exit_code == 0);  // replaces a report
  CHECK(whole_report(s / "rep", 2));
  CHECK(slurp(s / "rep.tmp/keep") == "1");
  CHECK(slurp(s / "rep.old/keep") == "2");
  CHECK(temporaries(s) == 0);
  // An empty directory is new enough.
  fs::create_directories(s / "fresh");
  CHECK(cli(s, kClaim + " --out fresh").exit_code == 0);
  CHECK(whole_report(s / "fresh", 1));
}

TEST_CASE("a kill at any point of the swap leaves the old report or the new one", "[faults]") {
  Scratch s("faults_out_kills");
  REQUIRE(cli(s, kClaim + " --out rep").exit_code == 0);
  const std::string before = slurp(s / "rep/report.json");
  // Killed after the new report was written, before the swap: the old one stays.
  CHECK(cli(s, kTwo + " --out rep", "report-written").exit_code == 128 + 9);
  CHECK(whole_report(s / "rep", 1));
  CHECK(slurp(s / "rep/report.json") == before);
  // Killed right after the swap: the new one is in place.
  CHECK(cli(s, kTwo + " --out rep", "report-swapped").exit_code == 128 + 9);
  CHECK(whole_report(s / "rep", 2));
  // The killed runs' temporaries are removed by the next run, which still works.
  CHECK(temporaries(s) > 0);
  CHECK(cli(s, kClaim + " --out rep").exit_code == 0);
  CHECK(whole_report(s / "rep", 1));
  CHECK(temporaries(s) == 0);
}

TEST_CASE("concurrent runs with one --out DIR both succeed, and DIR is whole", "[faults]") {
  Scratch s("faults_out_concurrent");
  // Six pairs; the sanitizer pass (scale 0.1) races two: one to create DIR, one to replace it.
  const int pairs = 2 * stabgeom::test::scaled(3);
  for (int pair = 0; pair < pairs; ++pair) {
    INFO(pair);
    if (pair % 2 == 0) fs::remove_all(s / "rep");  // half of them race to create DIR
    const std::string exe = std::string("'") + STABGEOM_EXE + "'";
    const auto r = run("/bin/sh", {"-c", "cd '" + s.dir.string() + "' && (" + exe + " " + kClaim + " --out rep >/dev/null; echo a$?) & (" +
                                             exe + " " + kClaim + " --out rep >/dev/null; echo b$?) & wait"});
    CHECK(r.out.find("a0") != std::string::npos);
    CHECK(r.out.find("b0") != std::string::npos);
    CHECK(whole_report(s / "rep", 1));
  }
  CHECK(temporaries(s) == 0);
}

TEST_CASE("a checkpoint that was edited is refused, naming the claim", "[faults]") {
  Scratch s("faults_checkpoints");
  const std::string args = kTwo + " --checkpoint cp.json";
  const auto clean = cli(s, args);
  REQUIRE(clean.exit_code == 0);
  const std::string good = slurp(s / "cp.json");
  // Resumed from an intact checkpoint: the same bytes.
  CHECK(cli(s, args).out == clean.out);
  auto tampered = [&](const std::string& what, const std::string& content, const std::string& expected) {
    INFO(what);
    spit(s / "cp.json", content);
    const auto r = cli(s, args);
    CHECK(r.exit_code == 2);
    CHECK(r.out.empty());
    CHECK(r.err.find("[bad-checkpoint]") != std::string::npos);
    CHECK(r.err.find(expected) != std::string::npos);
    CHECK(slurp(s / "cp.json") == content);  // refused, not overwritten
  };
  auto j = nlohmann::ordered_json::parse(good);
  {
    auto flipped = j;  // refuted -> confirmed (proved), as a hand edit would
    flipped["done"]["nik23.stodola"]["json"]["verdict"] = "confirmed";
    flipped["done"]["nik23.stodola"]["json"]["strength"] = "proved";
    tampered("a flipped verdict", flipped.dump(1), "nik23.stodola");
  }
  {
    std::string one = good;  // one changed byte in the stored text
    const auto at = one.find("refuted");
    REQUIRE(at != std::string::npos);
    one[at] = 'R';
    tampered("one changed byte", one, "does not match its digest");
  }
  {
    auto nulled = j;
    nulled["done"]["nik22.n5.mu2"]["text"] = nullptr;
    tampered("a null field", nulled.dump(1), "the entry of nik22.n5.mu2 is malformed");
  }
  {
    auto moved = j;  // a certificate moved to a point that violates nothing, digest and all
    moved["done"]["nik23.stodola"]["json"]["certificate"]["params"]["a[2]"] = "1";
    tampered("a moved certificate", moved.dump(1), "nik23.stodola");
  }
  // An existing path that cannot be read as a file is refused, never overwritten.
  fs::remove(s / "cp.json");
  fs::create_directories(s / "cp.json");
  const auto dir = cli(s, args);
  CHECK(dir.exit_code == 2);
  CHECK(dir.err.find("it is a directory") != std::string::npos);
  CHECK(dir.err.find("[cannot-write]") != std::string::npos);
  CHECK(fs::is_directory(s / "cp.json"));
}

TEST_CASE("a resumed run writes the same report as an uninterrupted one", "[faults]") {
  // Stored verdicts are rebuilt as objects, so --out works with --checkpoint: a run cut
  // short after its first claim (here: a run of that claim alone), resumed with --out.
  Scratch s("faults_checkpoint_report");
  const std::string two = "verify nik23.stodola nik22.n5.mu2 gk23.integral --budget 20";
  const auto full = cli(s, two + " --out full");
  REQUIRE(full.exit_code == 0);
  REQUIRE(cli(s, "verify nik23.stodola --budget 20 --checkpoint cp.json").exit_code == 0);
  const auto resumed = cli(s, two + " --checkpoint cp.json --out resumed");
  REQUIRE(resumed.exit_code == 0);
  CHECK(resumed.out == full.out);
  CHECK(slurp(s / "resumed/report.json") == slurp(s / "full/report.json"));
  for (const auto& e : fs::directory_iterator(s / "full/claims")) {
    INFO(e.path().filename().string());
    CHECK(slurp(s / ("resumed/claims/" + e.path().filename().string())) == slurp(e.path().string()));
  }
  // An entry without the data the report is rebuilt from is malformed.
  auto j = nlohmann::ordered_json::parse(slurp(s / "cp.json"));
  j["done"]["nik23.stodola"].erase("report");
  spit(s / "cp.json", j.dump(1));
  const auto r = cli(s, two + " --checkpoint cp.json");
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("the entry of nik23.stodola is malformed (no report data)") != std::string::npos);
}

TEST_CASE("claim files that are no regular file are refused at once", "[faults]") {
  Scratch s("faults_inputs");
  REQUIRE(::mkfifo((s / "fifo.toml").c_str(), 0600) == 0);
  fs::create_directories(s / "dir.toml");
  for (const std::string f : {"/dev/zero", "fifo.toml", "dir.toml"}) {
    INFO(f);
    const auto r = cli(s, "check " + f);  // a FIFO would block forever if it were opened
    CHECK(r.exit_code == 2);
    CHECK(r.out.empty());
    CHECK(r.err.find(f) != std::string::npos);
  }
}

TEST_CASE("seeds out of range are refused, not wrapped", "[faults]") {
  Scratch s("faults_seeds");
  for (const std::string seed : {"-1", "18446744073709551616", "99999999999999999999", "1e3", "0x10"}) {
    INFO(seed);
    const auto r = cli(s, kClaim + " --seed " + seed);
    CHECK(r.exit_code == 2);
    CHECK(r.err.find("expected a whole number 0 <= S < 2^64") != std::string::npos);
  }
  CHECK(cli(s, kClaim + " --seed 18446744073709551615").exit_code == 0);
}

TEST_CASE("a plot file (--svg) never touches a user's FILE.tmp, and refuses a directory", "[faults]") {
  Scratch s("faults_svg");
  spit(s / "plot.svg.tmp", "mine");
  const std::string region = "region --plane a0,a1 --coeffs _,_,1,1 --svg ";
  CHECK(cli(s, region + "plot.svg").exit_code == 0);
  CHECK(slurp(s / "plot.svg").find("<svg") != std::string::npos);
  CHECK(slurp(s / "plot.svg.tmp") == "mine");
  fs::create_directories(s / "plots");
  const auto r = cli(s, region + "plots");
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("it is a directory") != std::string::npos);
  CHECK(temporaries(s) == 0);
}
