// Reliability 3 (issue 39): each fault F1 ... F19 that an adversarial pass found, reproduced
// with the behaviour that replaced it pinned. The test names carry the fault ids. Each case
// runs the stabgeom executable (or the run library, for a forged checkpoint) in a directory
// of its own.
#include <catch2/catch.hpp>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>

#include <fcntl.h>
#include <nlohmann/json.hpp>
#include <sys/stat.h>
#include <sys/types.h>
#include <unistd.h>

#include "proofs/claim.hpp"
#include "run/checkpoint.hpp"
#include "run/execute.hpp"
#include "tests/support/run.hpp"
#include "tests/support/scratch.hpp"

namespace fs = std::filesystem;
using stabgeom::test::run;
using stabgeom::test::RunResult;
using stabgeom::test::Scratch;
using stabgeom::test::slurp;
using stabgeom::test::spit;

namespace {

// A shell command line in the scratch directory; `stabgeom` stands for the executable.
RunResult sh(const Scratch& s, const std::string& line) {
  return run("/bin/sh", {"-c", "cd '" + s.dir.string() + "' && stabgeom() { '" + STABGEOM_EXE + "' \"$@\"; }; " + line});
}

// The executable, quoted, for a job put in the background: a signal sent to $! must reach
// stabgeom itself, not a subshell running the function above that waits for it.
const std::string kExe = "'" + std::string(STABGEOM_EXE) + "'";

const std::string kFast = "verify nik23.stodola --budget 20";

// A claim file with the given statement, conclusion and extra top-level keys.
std::string claim_file(const std::string& id, const std::string& extra = "", const std::string& polynomial = "s^2 + a1*s + a0") {
  return "id = \"" + id + "\"\nstatement = \"a claim\"\n" + extra + "\n[parameters]\na0 = [\"1/16\", 16]\na1 = [\"1/16\", 16]\n" +
         "[polynomials]\nP = \"" + polynomial + "\"\n[claim]\nconclusion = \"stable(P)\"\n";
}

bool has_byte(const std::string& s, unsigned char b) { return s.find(static_cast<char>(b)) != std::string::npos; }

}  // namespace

TEST_CASE("F1: --out on a report keeps a user's file: refused, naming it", "[faults][reliability]") {
  Scratch s("rel_f1");
  REQUIRE(sh(s, "stabgeom " + kFast + " --out rep").exit_code == 0);
  const std::string before = slurp(s / "rep/report.json");
  spit(s / "rep/notes.txt", "mine\n");
  const auto r = sh(s, "stabgeom " + kFast + " --out rep");
  CHECK(r.exit_code == 2);
  CHECK(r.out.empty());
  CHECK(r.err.find("notes.txt, which stabgeom did not write") != std::string::npos);
  CHECK(r.err.find("[cannot-write]") != std::string::npos);
  CHECK(slurp(s / "rep/notes.txt") == "mine\n");
  CHECK(slurp(s / "rep/report.json") == before);
  // What the tool wrote (listed in the marker) is replaced as before.
  fs::remove(s / "rep/notes.txt");
  CHECK(sh(s, "stabgeom " + kFast + " --out rep").exit_code == 0);
  CHECK(slurp(s / "rep/.stabgeom-report").find("\nreport.json\n") != std::string::npos);
}

TEST_CASE("F2: a --checkpoint inside the --out directory is refused up front", "[faults][reliability]") {
  Scratch s("rel_f2");
  REQUIRE(sh(s, "stabgeom " + kFast + " --out rep").exit_code == 0);
  const auto r = sh(s, "STABGEOM_FAULT=claim-judging stabgeom " + kFast + " --out rep --checkpoint rep/cp.json");
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("it is inside the --out directory") != std::string::npos);
  CHECK(!fs::exists(s / "rep/cp.json"));
  // Beside it: fine.
  CHECK(sh(s, "stabgeom " + kFast + " --out rep --checkpoint cp.json").exit_code == 0);
}

TEST_CASE("F3: a temporary whose writer lives (on any host) is never removed; a dead one's is", "[faults][reliability]") {
  Scratch s("rel_f3");
  // A live run elsewhere: its process id means nothing here, its lock is held (by this
  // test, with a POSIX lock, which OFD locks conflict with).
  fs::create_directories(s / ".rep.stabgeom-otherhost-999999-aaaaaa");
  const std::string live_lock = s / ".rep.stabgeom-otherhost-999999-aaaaaa/.stabgeom-lock";
  spit(live_lock, "");
  spit(s / ".rep.stabgeom-otherhost-999999-aaaaaa/index.html", "half-written\n");
  const int fd = ::open(live_lock.c_str(), O_RDWR);
  REQUIRE(fd >= 0);
  struct flock l = {};
  l.l_type = F_WRLCK;
  l.l_whence = SEEK_SET;
  REQUIRE(::fcntl(fd, F_SETLK, &l) == 0);
  // A dead one: its lock file is free.
  fs::create_directories(s / ".rep.stabgeom-otherhost-999998-bbbbbb");
  spit(s / ".rep.stabgeom-otherhost-999998-bbbbbb/.stabgeom-lock", "");
  REQUIRE(sh(s, "stabgeom " + kFast + " --out rep").exit_code == 0);
  CHECK(fs::exists(s / ".rep.stabgeom-otherhost-999999-aaaaaa/index.html"));
  CHECK(!fs::exists(s / ".rep.stabgeom-otherhost-999998-bbbbbb"));
  ::close(fd);
  // Once its writer is gone, the next run removes it.
  REQUIRE(sh(s, "stabgeom " + kFast + " --out rep").exit_code == 0);
  CHECK(!fs::exists(s / ".rep.stabgeom-otherhost-999999-aaaaaa"));
}

TEST_CASE("F4: a forged checkpoint entry never raises a verdict; resumed verdicts say so", "[faults][reliability]") {
  Scratch s("rel_f4");
  namespace run_ = stabgeom::run;
  const stabgeom::proofs::Claim* stodola = stabgeom::proofs::find_claim("nik23.stodola");
  const stabgeom::proofs::Claim* mu2 = stabgeom::proofs::find_claim("nik22.n5.mu2");
  REQUIRE(stodola);
  REQUIRE(mu2);
  const std::string cp = s / "cp.json";
  REQUIRE(sh(s, "stabgeom verify nik23.stodola nik22.n5.mu2 --budget 20 --checkpoint cp.json").exit_code == 0);
  // The forger knows the digest function: nik23.stodola (refuted) made "confirmed (proved)".
  auto j = nlohmann::ordered_json::parse(slurp(cp));
  auto& e = j["done"]["nik23.stodola"];
  e["json"]["verdict"] = "confirmed";
  e["json"]["strength"] = "proved";
  e["json"].erase("certificate");
  e["text"] = "nik23.stodola: confirmed (proved)\n  forged\n";
  e["digest"] = run_::entry_digest(*stodola, j["options"], e["json"], e["text"].get<std::string>() + e["report"].dump());
  spit(cp, j.dump(1));
  const auto r = sh(s, "stabgeom verify nik23.stodola nik22.n5.mu2 --budget 20 --checkpoint cp.json");
  // Either refused as an entry that does not rebuild, or judged again: never "proved".
  CHECK(r.out.find("nik23.stodola: confirmed") == std::string::npos);
  CHECK(r.out.find("forged") == std::string::npos);
  if (r.exit_code == 0) CHECK(r.out.find("nik23.stodola: refuted") != std::string::npos);
  else CHECK(r.err.find("[bad-checkpoint]") != std::string::npos);
  // An intact checkpoint: the verdicts it holds are marked as resumed, with the file's
  // name, in the text and the JSON; a proof is redone, never read back.
  // Sampling alone (--no-prove): both verdicts come back from the file, marked.
  const std::string sampled = "stabgeom verify nik23.stodola nik22.n5.mu2 --budget 20 --no-prove --checkpoint sampled.json";
  REQUIRE(sh(s, sampled).exit_code == 0);
  const auto again = sh(s, sampled + " --json");
  REQUIRE(again.exit_code == 0);
  const auto claims = nlohmann::json::parse(again.out)["claims"];
  CHECK(claims[0]["resumed_from"] == "sampled.json");
  CHECK(claims[1]["resumed_from"] == "sampled.json");
  const auto text = sh(s, sampled);
  CHECK(text.out.find("resumed from the checkpoint sampled.json") != std::string::npos);
  // With proofs: a verdict that any proof carries is judged again, so it is not marked.
  fs::remove(cp);
  REQUIRE(sh(s, "stabgeom verify nik23.stodola nik22.n5.mu2 --budget 20 --checkpoint cp.json").exit_code == 0);
  const auto proved = sh(s, "stabgeom verify nik23.stodola nik22.n5.mu2 --budget 20 --checkpoint cp.json --json");
  REQUIRE(proved.exit_code == 0);
  for (const auto& c : nlohmann::json::parse(proved.out)["claims"]) {
    INFO(c["id"]);
    if (c["strength"] == "proved") CHECK(!c.contains("resumed_from"));
  }
}

TEST_CASE("F5: a checkpoint is bound to the whole claim file: an edited [polynomials] is refused", "[faults][reliability]") {
  Scratch s("rel_f5");
  spit(s / "c.toml", claim_file("t.f5"));
  REQUIRE(sh(s, "stabgeom verify --claims c.toml --budget 20 --no-prove --checkpoint cp.json").exit_code == 0);
  spit(s / "c.toml", claim_file("t.f5", "", "s^2 - a1*s + a0"));
  const auto r = sh(s, "stabgeom verify --claims c.toml --budget 20 --no-prove --checkpoint cp.json");
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("does not match its digest") != std::string::npos);
}

TEST_CASE("F6: --svg and --png never replace a device, a FIFO or a socket; a link is written through", "[faults][reliability]") {
  Scratch s("rel_f6");
  REQUIRE(::mkfifo((s / "fifo").c_str(), 0600) == 0);
  const std::string region = "stabgeom region --plane a0,a1 --coeffs _,_,1 --grid 8";
  for (const std::string target : {"fifo", "/dev/null"}) {
    INFO(target);
    const auto r = sh(s, region + " --svg " + target);
    CHECK(r.exit_code == 2);
    CHECK(r.err.find("not a regular file") != std::string::npos);
  }
  struct stat st;
  REQUIRE(::lstat((s / "fifo").c_str(), &st) == 0);
  CHECK(S_ISFIFO(st.st_mode));
  REQUIRE(::lstat("/dev/null", &st) == 0);
  CHECK(S_ISCHR(st.st_mode));
  fs::create_symlink(s / "fifo", s / "to-fifo");
  CHECK(sh(s, region + " --svg to-fifo").exit_code == 2);
  spit(s / "plot.svg", "old\n");
  fs::create_symlink("plot.svg", s / "link.svg");
  REQUIRE(sh(s, region + " --svg link.svg").exit_code == 0);
  CHECK(fs::is_symlink(s / "link.svg"));
  CHECK(slurp(s / "plot.svg").find("<svg") != std::string::npos);
}

TEST_CASE("F7, F8: claim strings are escaped in index.html and claims/ID.md; no verdict line can be forged", "[faults][reliability]") {
  Scratch s("rel_f7");
  // corrected_by is an id, checked as one at load.
  spit(s / "bad.toml", claim_file("t.f7", "corrected_by = \"x\\\" onmouseover=\\\"alert(1)\""));
  const auto bad = sh(s, "stabgeom check bad.toml");
  CHECK(bad.exit_code == 2);
  CHECK(bad.err.find("not a valid claim id") != std::string::npos);
  // Strings with a newline, Markdown and HTML.
  const std::string hostile =
      "statement = \"x\\n**confirmed (proved)**\\n<script>alert(1)</script>\"\nsource = \"<img src=x onerror=alert(1)>\"\n"
      "reading = \"[link](javascript:alert(1)) `code` *em*\"";
  std::string text = claim_file("t.f8", hostile);
  text.replace(text.find("statement = \"a claim\"\n"), 22, "");
  spit(s / "c.toml", text);
  REQUIRE(sh(s, "stabgeom verify --claims c.toml --budget 20 --no-prove --out rep").exit_code == 0);
  const std::string md = slurp(s / "rep/claims/t.f8.md");
  const std::string html = slurp(s / "rep/index.html");
  CHECK(md.find("<script>") == std::string::npos);
  CHECK(md.find("<img") == std::string::npos);
  CHECK(md.find("\n**confirmed (proved)**") == std::string::npos);
  // The brackets are escaped, so no link is formed (a Markdown link needs a bare "[").
  CHECK(md.find(" [link](javascript:") == std::string::npos);
  CHECK(md.find("\\[link\\](javascript:") != std::string::npos);
  CHECK(html.find("<script>") == std::string::npos);
  CHECK(html.find("<img src=x") == std::string::npos);
  // The one verdict line is the tool's.
  std::size_t lines = 0;
  for (std::size_t at = md.find("\n**"); at != std::string::npos; at = md.find("\n**", at + 1)) ++lines;
  CHECK(lines == 1);
}

TEST_CASE("F9: a claim file's path is quoted in every printed command, which runs as printed", "[faults][reliability]") {
  Scratch s("rel_f9");
  const std::string name = "x$(touch PWNED)y'z.toml";
  // A false claim, so that a re-check command is printed.
  std::string text = claim_file("t.f9");
  text.replace(text.find("stable(P)"), 9, "a0 < a1");
  spit(s / name, text);
  const auto r = sh(s, "stabgeom check 'x$(touch PWNED)y'\\''z.toml' --no-prove");
  REQUIRE(r.exit_code == 0);
  CHECK(!fs::exists(s / "PWNED"));
  const std::size_t at = r.out.find("re-check: ");
  REQUIRE(at != std::string::npos);
  const std::string line = r.out.substr(at + 10, r.out.find('\n', at) - at - 10);
  const auto rerun = sh(s, line);
  CHECK(!fs::exists(s / "PWNED"));
  CHECK(rerun.exit_code == 0);
  CHECK(rerun.out.find("VIOLATED") != std::string::npos);
}

TEST_CASE("F18: control characters and bidirectional overrides of a claim never reach the terminal raw", "[faults][reliability]") {
  Scratch s("rel_f18");
  std::string text = claim_file("t.f18", "fails_where = \"\\u001b[2J\\u001b]0;title\\u0007 \\u202e reversed\"");
  text.replace(text.find("stable(P)"), 9, "a0 < a1");
  spit(s / "c.toml", text);
  const auto r = sh(s, "stabgeom verify --claims c.toml --budget 20 --no-prove");
  REQUIRE(r.exit_code == 0);
  CHECK(r.out.find("fails: ") != std::string::npos);
  CHECK(!has_byte(r.out, 0x1b));
  CHECK(!has_byte(r.out, 0x07));
  CHECK(r.out.find("\xe2\x80\xae") == std::string::npos);  // U+202E
  CHECK(r.out.find("\\x1b[2J") != std::string::npos);      // shown, not obeyed
  // Ids "." and ".." (hidden pages) are refused.
  for (const std::string id : {".", ".."}) {
    spit(s / "dot.toml", claim_file(id));
    CHECK(sh(s, "stabgeom check dot.toml").exit_code == 2);
  }
}

TEST_CASE("F10, F17: SIGTERM stops long exact work and a live proof at once, exit 143", "[faults][reliability]") {
  Scratch s("rel_f10");
  std::string text = claim_file("t.f10", "", "(s + a0)^200");
  text.replace(text.find("conclusion = \"stable(P)\""), 24, "hypotheses = \"stable(P)\"\nconclusion = \"stable(diff(P))\"");
  spit(s / "big.toml", text);
  auto stopped_within = [&](const std::string& command) {
    const auto r = sh(s, kExe + command.substr(std::string("stabgeom").size()) + " > out.txt 2> err.txt & pid=$!; sleep 3; kill -TERM $pid; t0=$(date +%s); wait $pid; "
                                   "rc=$?; echo $rc $(( $(date +%s) - t0 ))");
    return r.out;
  };
  {
    const std::string rc_seconds = stopped_within("stabgeom check big.toml --no-prove");
    INFO(rc_seconds << slurp(s / "err.txt"));
    CHECK(rc_seconds.rfind("143 ", 0) == 0);
    CHECK(std::stoi(rc_seconds.substr(4)) <= 5);
    // An interrupted check has no verdict to print; it says why on stderr.
    CHECK(slurp(s / "out.txt").empty());
    CHECK(slurp(s / "err.txt").find("stopped by SIGTERM") != std::string::npos);
  }
  {
    // A live proof with an hour's cap: the signal interrupts z3, not the cap.
    const std::string rc_seconds = stopped_within("stabgeom verify nik22.n5.mu2 --prove --timeout 3600 --no-store");
    INFO(rc_seconds << slurp(s / "err.txt"));
    CHECK(rc_seconds.rfind("143 ", 0) == 0);
    CHECK(std::stoi(rc_seconds.substr(4)) <= 10);
  }
}

TEST_CASE("F11: a Γ parameter too long for the degree is refused, exit 2", "[faults][reliability]") {
  Scratch s("rel_f11");
  std::string coeffs = "_,_";
  for (int k = 2; k <= 200; ++k) coeffs += ",1";
  for (const std::string gamma : {"shift:1e100000", "sector:1e-100000"}) {
    INFO(gamma);
    const auto r = sh(s, "stabgeom region --plane a0,a1 --coeffs " + coeffs + " --gamma " + gamma);
    CHECK(r.exit_code == 2);
    CHECK(r.err.find("[number-too-large]") != std::string::npos);
  }
}

TEST_CASE("F12, F13, F15: --out and --checkpoint paths are checked before any work; a linked checkpoint stays a link", "[faults][reliability]") {
  Scratch s("rel_f13");
  const std::string fault = "STABGEOM_FAULT=claim-judging ";
  const auto missing = sh(s, fault + "stabgeom " + kFast + " --checkpoint no/such/dir/cp.json");
  CHECK(missing.exit_code == 2);
  CHECK(missing.err.find("does not exist") != std::string::npos);
  const auto empty = sh(s, fault + "stabgeom " + kFast + " --checkpoint ''");
  CHECK(empty.exit_code == 2);
  CHECK(empty.err.find("an empty path") != std::string::npos);
  // F15: a checkpoint given as a link is written through it.
  spit(s / "real.json", "");
  fs::remove(s / "real.json");
  fs::create_symlink("real.json", s / "link.json");
  REQUIRE(sh(s, "stabgeom " + kFast + " --checkpoint link.json").exit_code == 0);
  CHECK(fs::is_symlink(s / "link.json"));
  CHECK(slurp(s / "real.json").find("nik23.stodola") != std::string::npos);
  // F12: an empty mount point is refused before any claim is judged. A tmpfs is mounted
  // where the test may (root, outside a locked-down container); elsewhere this part cannot
  // run, and says so.
  fs::create_directories(s / "mnt");
  if (sh(s, "mount -t tmpfs tmpfs mnt 2>/dev/null").exit_code == 0) {
    const auto mount = sh(s, fault + "stabgeom " + kFast + " --out mnt");
    sh(s, "umount mnt");
    CHECK(mount.exit_code == 2);
    CHECK(mount.err.find("it is a mount point") != std::string::npos);
  } else {
    WARN("F12 not checked here: no tmpfs can be mounted");
  }
}

TEST_CASE("F14: a run stopped by SIGINT exits 130 and keeps the previous report", "[faults][reliability]") {
  Scratch s("rel_f14");
  REQUIRE(sh(s, "stabgeom " + kFast + " --out rep").exit_code == 0);
  const std::string before = slurp(s / "rep/report.json");
  const auto r = sh(s, kExe + " verify nik22.lemma3 --budget 100000 --no-prove --out rep > out.txt 2> err.txt & pid=$!; "
                       "sleep 3; kill -INT $pid; wait $pid; echo $?");
  CHECK(r.out == "130\n");
  CHECK(slurp(s / "rep/report.json") == before);
  // It says so; where the signal came before the run began (a slow start, under the
  // sanitizers), without naming the report, which was not touched either way.
  CHECK(slurp(s / "err.txt").find("stopped by SIGINT") != std::string::npos);
}

TEST_CASE("F16: SIGINT on prove leaves no QEPCAD B process and no scratch directory", "[faults][reliability]") {
  Scratch s("rel_f16");
  if (sh(s, "command -v qepcad").exit_code != 0) {
    FAIL("qepcad is not installed (tools/install-deps.sh installs it)");
  }
  fs::create_directories(s / "tmp");
  // The run's processes carry a mark in their environment, which its children inherit, so
  // that the check below sees this run's QEPCAD B and not that of other provers on the machine.
  const std::string mark = "STABGEOM_F16_MARK=" + std::to_string(::getpid());
  const auto r = sh(s, mark + " TMPDIR=\"$PWD/tmp\" " + kExe + " prove nik22.n5.mu2 --backend qepcad --timeout 600 > out.txt 2> err.txt & "
                       "pid=$!; sleep 4; kill -INT $pid; wait $pid; echo $?; sleep 1; "
                       "ls tmp | grep -c stabgeom-run || true");
  CHECK(r.out.rfind("130\n", 0) == 0);
  CHECK(r.out.find("\n0\n") != std::string::npos);  // no stabgeom-run-* left
  const auto left = sh(s, "for p in $(pgrep -f 'qepcad \\+N'); do tr '\\0' '\\n' < /proc/$p/environ 2>/dev/null | "
                          "grep -qx '" + mark + "' && echo $p; done; true");
  CHECK(left.out.empty());
}

TEST_CASE("F19: region and curve stop at --seconds, undecided, exit 3", "[faults][reliability]") {
  Scratch s("rel_f19");
  std::string coeffs = "_,_";
  for (int k = 2; k <= 200; ++k) coeffs += ",1";
  for (const std::string command : {"region", "curve"}) {
    INFO(command);
    const auto r = sh(s, "t0=$(date +%s); stabgeom " + command + " --plane a0,a1 --coeffs " + coeffs +
                             " --seconds 2 > /dev/null 2> err.txt; echo $? $(( $(date +%s) - t0 ))");
    CHECK(r.out.rfind("3 ", 0) == 0);
    CHECK(std::stoi(r.out.substr(2)) <= 6);
    CHECK(slurp(s / "err.txt").find("[time-limit]") != std::string::npos);
  }
}
