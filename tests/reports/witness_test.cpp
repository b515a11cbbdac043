// Every re-check command of the committed report (reports/generated/catalogue/report.json) runs:
// each certificate's (and each first-found point's) reproduces a violation, decided exactly,
// and each witness's command runs as printed. Labelled "report": once per CI run.
#include <catch2/catch.hpp>

#include <fstream>
#include <set>
#include <string>

#include <nlohmann/json.hpp>

#include "tests/support/run.hpp"

using stabgeom::test::run;

TEST_CASE("every re-check command of the committed report reproduces what it claims", "[report]") {
  std::ifstream in(std::string(STABGEOM_REPORTS) + "/report.json");
  REQUIRE(in);
  const auto report = nlohmann::json::parse(in);
  std::set<std::string> violations, witnesses;
  for (const auto& c : report["claims"])
    for (const char* key : {"certificate", "found", "representative", "worst_case"}) {
      if (!c.contains(key)) continue;
      const auto& e = c[key];
      if (e.contains("recheck") && (std::string(key) == "certificate" || std::string(key) == "found"))
        violations.insert(e["recheck"].get<std::string>());
      for (const auto& w : e["witnesses"])
        if (!w["recheck"].get<std::string>().empty()) witnesses.insert(w["recheck"].get<std::string>());
    }
  auto shell = [](const std::string& line, const std::string& extra) {
    REQUIRE(line.rfind("stabgeom ", 0) == 0);  // the command as a reader copies it
    return run("/bin/sh", {"-c", "exec '" + std::string(STABGEOM_EXE) + "' " + line.substr(9) + extra});
  };
  for (const auto& line : violations) {
    INFO(line);
    const auto r = shell(line, " --json");
    REQUIRE(r.exit_code == 0);
    CHECK(nlohmann::json::parse(r.out)["violated"] == true);
  }
  for (const auto& line : witnesses) {
    INFO(line);
    const auto r = shell(line, "");
    INFO(r.err);
    CHECK(r.exit_code == 0);
    CHECK_FALSE(r.out.empty());
  }
  CHECK(violations.size() >= 20);
  CHECK(witnesses.size() >= 100);
}

namespace {

// Every command line the JSON of a report prints: re-checks (certificates, witnesses,
// parts, degrees), reruns, and the reruns of stored proofs.
void collect(const nlohmann::json& j, std::set<std::string>& out) {
  if (j.is_object()) {
    for (const auto& [key, value] : j.items()) {
      if ((key == "recheck" || key == "rerun") && value.is_string() && !value.get<std::string>().empty())
        out.insert(value.get<std::string>());
      else collect(value, out);
    }
  } else if (j.is_array()) {
    for (const auto& x : j) collect(x, out);
  }
}

}  // namespace

TEST_CASE("every other command line printed in the committed reports runs as printed", "[report]") {
  // From the checkout's root, as the reports' paths are written. The certificates' and the
  // witnesses' re-checks are the test above; here: the parts' and degrees' re-checks, each
  // plain solver's rerun of a stored proof (to its end: unsat, or QEPCAD B's FALSE), and
  // the reruns of verify and prove, one of each form (the claim id aside: they take
  // minutes), for three seconds, in which they must not be refused.
  std::set<std::string> lines, covered;
  for (const std::string& dir : {std::string(STABGEOM_REPORTS), std::string(STABGEOM_PROOFS)}) {
    std::ifstream in(dir + "/report.json");
    REQUIRE(in);
    const auto report = nlohmann::json::parse(in);
    collect(report, lines);
    for (const auto& c : report["claims"])
      for (const char* key : {"certificate", "found", "representative", "worst_case"})
        if (c.contains(key)) collect(c[key], covered);
  }
  std::set<std::string> forms;  // of the reruns: the line with its claim id (third word) taken out
  int reruns = 0, solvers = 0, rechecks = 0;
  for (const auto& line : lines) {
    if (covered.count(line)) continue;
    INFO(line);
    const bool stabgeom = line.rfind("stabgeom ", 0) == 0;
    const bool rerun = line.rfind("stabgeom verify ", 0) == 0 || line.rfind("stabgeom prove ", 0) == 0;
    if (rerun) {
      const auto id = line.find(' ', 9) + 1;
      if (!forms.insert(line.substr(0, id) + line.substr(line.find(' ', id))).second) continue;
    }
    const std::string command = stabgeom ? "'" + std::string(STABGEOM_EXE) + "' " + line.substr(9) : line;
    const auto r = run("/bin/sh", {"-c", "cd '" + std::string(STABGEOM_SOURCE_DIR) + "' && " + (rerun ? "exec timeout -s KILL 3 " : "") + command});
    INFO(r.err);
    if (rerun) {
      CHECK((r.exit_code == 0 || r.exit_code == 137));  // done, or still at work when stopped
      CHECK(r.err.find("[bad-usage]") == std::string::npos);
      ++reruns;
    } else if (!stabgeom) {
      CHECK(r.exit_code == 0);
      CHECK((r.out == "unsat\n" || r.out.find("An equivalent quantifier-free formula:\n\nFALSE\n") != std::string::npos));
      ++solvers;
    } else {
      CHECK(r.exit_code == 0);
      CHECK_FALSE(r.out.empty());
      ++rechecks;
    }
  }
  CHECK(reruns >= 2);     // verify (seed and budget), prove (timeout, seed, budget, effort)
  CHECK(solvers >= 50);   // the stored proofs the catalogue's verdicts name
  CHECK(rechecks >= 5);   // the refuted degrees without a certificate of their own (Stodola's n = 4 ... 8)
}
