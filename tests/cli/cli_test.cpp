// End-to-end runs of the stabgeom executable, as a user types them.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <fstream>
#include <sstream>

#include "tests/support/run.hpp"

using stabgeom::test::run;

namespace {
stabgeom::test::RunResult stabgeom_cli(const std::vector<std::string>& args) {
  return run(STABGEOM_EXE, args);
}

void check_bad_input(const std::vector<std::string>& args, const std::string& message) {
  const auto r = stabgeom_cli(args);
  CHECK(r.exit_code == 2);
  CHECK(r.out.empty());
  CHECK(r.err == "stabgeom: " + message + "\n");
}
}  // namespace

TEST_CASE("stabgeom hurwitz --json reports the root counts", "[cli][hurwitz]") {
  const auto r = stabgeom_cli({"hurwitz", "--json", "6", "11", "6", "1"});
  REQUIRE(r.exit_code == 0);
  CHECK(r.err.empty());
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["stable"] == true);
  CHECK(j["rhp"] == 0);
  CHECK(j["axis"] == 0);
  CHECK(j["lhp"] == 3);
  CHECK(j["degree"] == 3);
}

TEST_CASE("stabgeom hurwitz takes negative numbers, fractions and decimals", "[cli][hurwitz]") {
  // (s - 1/2)(s + 1/4)(s^2 + 1) = -1/8 - 1/4 s + 7/8 s^2 - 1/4 s^3 + s^4
  const auto r = stabgeom_cli({"hurwitz", "--json", "-1/8", "-0.25", "7/8", "-2.5e-1", "1"});
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["stable"] == false);
  CHECK(j["rhp"] == 1);
  CHECK(j["axis"] == 2);
  CHECK(j["lhp"] == 1);
}

TEST_CASE("stabgeom hurwitz reports the true degree after leading zeros", "[cli][hurwitz]") {
  const auto r = stabgeom_cli({"hurwitz", "--json", "1", "2", "0", "0"});
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["degree"] == 1);
  CHECK(j["given_degree"] == 3);
  CHECK(j["stable"] == true);
  const auto text = stabgeom_cli({"hurwitz", "1", "2", "0", "0"});
  CHECK(text.out.find("leading zero coefficients dropped") != std::string::npos);
}

TEST_CASE("stabgeom hurwitz prints a readable verdict", "[cli][hurwitz]") {
  const auto r = stabgeom_cli({"hurwitz", "1", "0", "1"});
  REQUIRE(r.exit_code == 0);
  CHECK(r.out ==
        "P(s) = 1 + s^2\n"
        "degree 2: 0 root(s) in the open right half-plane, 2 on the imaginary axis, 0 in the "
        "open left half-plane\n"
        "not stable  [decided by the exact test]\n");
}

TEST_CASE("stabgeom hurwitz rejects bad input with exit code 2 and nothing on stdout",
          "[cli][hurwitz][errors]") {
  const std::string form = "expected an exact rational such as -7, 3/2, 0.125, .5, 1e-3 or 2.5e+4";
  check_bad_input({"hurwitz", "1", "x"},
                  "hurwitz coefficient c1: unexpected character 'x' (read \"x\"; " + form + ") [bad-number]");
  check_bad_input({"hurwitz", "1", "1/0"},
                  "hurwitz coefficient c1: the denominator is zero (read \"1/0\"; expected a non-zero "
                  "denominator) [zero-denominator]");
  check_bad_input({"hurwitz", "0", "0", "0"},
                  "hurwitz: all coefficients are zero (expected a polynomial with a non-zero "
                  "coefficient) [zero-polynomial]");
  check_bad_input({"hurwitz"},
                  "hurwitz: no coefficients were given (expected coefficients c0 c1 ... cn, "
                  "ascending) [no-coefficients]");
  std::vector<std::string> huge{"hurwitz"};
  for (int k = 0; k <= 201; ++k) huge.push_back("1");
  check_bad_input(huge,
                  "hurwitz: the degree is beyond the limit (read \"201\"; expected degree <= 200) "
                  "[degree-too-large]");
  const auto unknown = stabgeom_cli({"hurwitz", "--bogus", "1"});
  CHECK(unknown.exit_code == 2);
  CHECK(unknown.out.empty());
  CHECK(unknown.err.find("[bad-usage]") != std::string::npos);
  const auto none = stabgeom_cli({});
  CHECK(none.exit_code == 2);
  CHECK(none.out.empty());
}

TEST_CASE("stabgeom --help and --version exit 0", "[cli]") {
  const auto help = stabgeom_cli({"--help"});
  CHECK(help.exit_code == 0);
  CHECK(help.out.find("hurwitz") != std::string::npos);
  const auto version = stabgeom_cli({"--version"});
  CHECK(version.exit_code == 0);
  CHECK(version.out.rfind("stabgeom ", 0) == 0);
}

TEST_CASE("the README's stabgeom examples print what the README says", "[cli][readme]") {
  // Every fenced block line "$ stabgeom ARGS  # comment" is run; the lines after it, up to
  // the next "$ " line or the end of the block, are its expected stdout + stderr.
  std::ifstream in(STABGEOM_README);
  REQUIRE(in);
  std::string line;
  bool in_block = false;
  int examples = 0;
  std::vector<std::string> args;
  std::string expected;
  auto finish = [&] {
    if (args.empty()) return;
    const auto r = stabgeom_cli(args);
    INFO("README example: stabgeom " << [&] {
      std::string s;
      for (const auto& a : args) s += a + " ";
      return s;
    }());
    CHECK(r.out + r.err == expected);
    ++examples;
    args.clear();
    expected.clear();
  };
  while (std::getline(in, line)) {
    if (line.rfind("```", 0) == 0) {
      finish();
      in_block = !in_block;
      continue;
    }
    if (!in_block) continue;
    if (line.rfind("$ stabgeom ", 0) == 0) {
      finish();
      std::string cmd = line.substr(11);
      cmd = cmd.substr(0, cmd.find('#'));
      std::istringstream words(cmd);
      for (std::string w; words >> w;) args.push_back(w);
    } else if (!args.empty()) {
      expected += line + "\n";
    }
  }
  CHECK(examples >= 2);
}
