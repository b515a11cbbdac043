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
