// The error ids: every id the sources throw is in the one table (geom/error_ids.hpp), every
// id of the table is thrown somewhere, and the table of docs/errors.md is a copy of it.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
#include <set>
#include <string>

#include "geom/error.hpp"
#include "geom/error_ids.hpp"

namespace {

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace

TEST_CASE("every error id thrown is in the one table and in docs/errors.md", "[error]") {
  std::set<std::string> table;
  for (const auto& e : stabgeom::kErrorIds) {
    CHECK_FALSE(e.meaning.empty());
    CHECK(table.insert(std::string(e.id)).second);  // no id twice
  }
  // The sources: fail("id", ...) and Error("id", ...), in every layer.
  std::set<std::string> thrown;
  const std::regex call(R"re(\b(?:fail|Error)\("([a-z0-9-]+)")re");
  const std::filesystem::path root = STABGEOM_SOURCE_DIR;
  for (const char* layer : {"geom", "proofs", "reports", "run", "cli", "aero", "tools"})
    for (const auto& f : std::filesystem::recursive_directory_iterator(root / layer)) {
      const auto ext = f.path().extension();
      if (ext != ".cpp" && ext != ".hpp") continue;
      const std::string text = slurp(f.path());
      for (std::sregex_iterator m(text.begin(), text.end(), call), end; m != end; ++m) {
        INFO(f.path().string());
        CHECK(table.count((*m)[1]) == 1);
        thrown.insert((*m)[1]);
      }
    }
  for (const auto& id : table) {
    INFO(id);
    CHECK(thrown.count(id) == 1);  // no id in the table that nothing throws
  }
  // The table of docs/errors.md: the same rows, in the same order.
  const std::string readme = slurp(root / "docs" / "errors.md");
  std::string rows;
  for (const auto& e : stabgeom::kErrorIds) rows += "| `" + std::string(e.id) + "` | " + std::string(e.meaning) + " |\n";
  CHECK(readme.find("| id | meaning |\n|---|---|\n" + rows) != std::string::npos);
  // And at run time: an id outside the table is a bug.
  CHECK_THROWS_AS(stabgeom::fail("no-such-id", "test", "", "", ""), stabgeom::InternalError);
  CHECK_THROWS_AS(stabgeom::fail("bad-number", "test", "", "", ""), stabgeom::Error);
}
