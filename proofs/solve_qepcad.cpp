// The QEPCAD B back-end (solve.hpp): the input is written by solve_z3.cpp (qepcad_input),
// from the same encoder as Z3's; here it is run as a subprocess and its answer read.
// QEPCAD B is a separate program, so its answer is independent of Z3's procedure; it shares
// the Lienard-Chipart encoding, and the Routh encoding (Z3) is the independent encoding.
#include <algorithm>
#include <chrono>
#include <sstream>
#include <string>

#include "proofs/solve.hpp"
#include "proofs/subprocess.hpp"

namespace stabgeom::proofs::solve {
namespace {

// saclib's cells: QEPCAD B's default (2M) is too few at degree 4. A run starts with 20M
// (about 80 MB, 0.25 s to set up) and, if QEPCAD B runs out ("Too few cells reclaimed"),
// is rerun once with 200M (about 800 MB) within what is left of its time.
constexpr long kCells = 20000000, kMoreCells = 200000000;

using Run = ProgramRun;

// Runs `qepcad +N<cells>` with `input` on its standard input, for at most `timeout` seconds.
Run run_qepcad(const std::string& input, double timeout, long cells = kCells) {
  return run_program({"qepcad", "+N" + std::to_string(cells)}, input, timeout, true);
}

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\r\n");
  if (a == std::string::npos) return {};
  return s.substr(a, s.find_last_not_of(" \t\r\n") - a + 1);
}

// The last non-empty line before QEPCAD B's statistics, for a note on why it gave up.
std::string last_words(const std::string& out) {
  std::istringstream in(out);
  std::string line, last;
  while (std::getline(in, line)) {
    line = trim(line);
    if (line.rfind("-----", 0) == 0) break;
    if (!line.empty() && line.find("=====") == std::string::npos) last = line;
  }
  return last.size() > 200 ? last.substr(0, 200) + "..." : last;
}

}  // namespace

std::string qepcad_version() {
  static const std::string version = [] {
    const Run r = run_qepcad("", 10);
    const auto at = r.output.find("Version B ");
    if (!r.started || at == std::string::npos) return std::string();
    const auto end = r.output.find_first_of(", \n", at + 10);
    return "qepcad B " + r.output.substr(at + 10, end - at - 10);
  }();
  return version;
}

std::string qepcad_command(const std::string& file, long cells) {
  return "qepcad +N" + std::to_string(cells ? cells : kCells) + " < " + file;
}

Attempt qepcad_part(const FileClaim::Part& part, double timeout) {
  Attempt a;
  a.encoding = Encoding::lienard_chipart;
  std::string why;
  bool too_large = false;
  const auto start = std::chrono::steady_clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  a.qepcad = qepcad_input(part, why, timeout, &too_large);
  if (a.qepcad.empty()) {
    a.answer = too_large ? Answer::unknown : Answer::unsupported;
    a.note = why;
    a.seconds = elapsed();
    return a;
  }
  a.qepcad_cells = kCells;
  Run r = run_qepcad(a.qepcad, std::max(0.001, timeout - elapsed()), kCells);
  if (!r.timed_out && r.output.find("Too few cells reclaimed") != std::string::npos && timeout - elapsed() > 1) {
    a.qepcad_cells = kMoreCells;
    r = run_qepcad(a.qepcad, timeout - elapsed(), kMoreCells);
  }
  a.seconds = elapsed();
  a.answer = Answer::unknown;
  if (!r.started) {
    a.note = "qepcad could not be started (is Debian's qepcad installed?)";
    return a;
  }
  if (r.timed_out) {
    a.note = "timeout";
    return a;
  }
  const std::string marker = "An equivalent quantifier-free formula:";
  const auto at = r.output.find(marker);
  if (at != std::string::npos) {
    std::istringstream rest(r.output.substr(at + marker.size()));
    std::string answer;
    rest >> answer;
    if (answer == "FALSE") {
      a.answer = Answer::unsat;
      return a;
    }
    if (answer == "TRUE") {
      a.answer = Answer::exists;
      return a;
    }
    a.note = "an answer that is neither TRUE nor FALSE: " + answer;
    return a;
  }
  a.note = "no answer: " + last_words(r.output);
  return a;
}

}  // namespace stabgeom::proofs::solve
