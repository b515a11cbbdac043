// End-to-end runs of the stabgeom executable, as a user types them.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>
#include <fstream>
#include <sstream>

#include "proofs/recheck.hpp"
#include "run/prove_units.hpp"
#include "tests/support/run.hpp"
#include "tests/support/scratch.hpp"
#include "tests/support/seed.hpp"

using stabgeom::test::run;

namespace {
stabgeom::test::RunResult stabgeom_cli(const std::vector<std::string>& args) {
  return run(STABGEOM_EXE, args);
}

// A command line as a POSIX shell splits it (defined below).
std::vector<std::string> shell_words(const std::string& line);

// The arguments that a printed "stabgeom ..." command line gives the CLI.
std::vector<std::string> stabgeom_args(const std::string& line) {
  auto words = shell_words(line);
  REQUIRE(words.size() >= 2);
  REQUIRE(words[0] == "stabgeom");
  words.erase(words.begin());
  return words;
}

void check_bad_input(const std::vector<std::string>& args, const std::string& message) {
  const auto r = stabgeom_cli(args);
  CHECK(r.exit_code == 2);
  CHECK(r.out.empty());
  CHECK(r.err == "stabgeom: " + message + "\n");
}

// The README and every page of docs/, in name order.
std::vector<std::string> doc_pages() {
  std::vector<std::string> pages{STABGEOM_README};
  std::vector<std::string> docs;
  for (const auto& e : std::filesystem::directory_iterator(std::string(STABGEOM_SOURCE_DIR) + "/docs"))
    if (e.path().extension() == ".md") docs.push_back(e.path().string());
  std::sort(docs.begin(), docs.end());
  pages.insert(pages.end(), docs.begin(), docs.end());
  return pages;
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
  CHECK(unknown.err.find("(expected the options of stabgeom hurwitz --help) [bad-usage]") != std::string::npos);
  const auto unconvertible = stabgeom_cli({"verify", "nik23.stodola", "--budget", "x"});
  CHECK(unconvertible.exit_code == 2);
  CHECK(unconvertible.err.find("--budget") != std::string::npos);
  CHECK(unconvertible.err.find("(expected the options of stabgeom verify --help) [bad-usage]") != std::string::npos);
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

TEST_CASE("the docs' stabgeom examples print what the docs say", "[cli][readme]") {
  // In the README and every page of docs/, every fenced block line "$ stabgeom ARGS  #
  // comment" is run; the lines after it, up to the next "$ " line or the end of the
  // block, are its expected stdout + stderr.
  int examples = 0;
  for (const std::string& page : doc_pages()) {
  INFO(page);
  std::ifstream in(page);
  REQUIRE(in);
  std::string line;
  bool in_block = false;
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
      // Shell words: white space separates, double quotes group, '#' starts a comment.
      std::string word;
      bool quoted = false, in_word = false;
      for (char c : line.substr(11)) {
        if (c == '"') {
          quoted = !quoted;
          in_word = true;
        } else if (!quoted && c == '#') {
          break;
        } else if (!quoted && (c == ' ' || c == '\t')) {
          if (in_word) args.push_back(word);
          word.clear();
          in_word = false;
        } else {
          word += c;
          in_word = true;
        }
      }
      if (in_word) args.push_back(word);
    } else if (!args.empty()) {
      expected += line + "\n";
    }
  }
  }
  CHECK(examples >= 9);  // the number the pages hold: none lost in a move
}

TEST_CASE("a section whose middle coefficient vanishes everywhere is empty, not degenerate", "[cli][region]") {
  // a0 + 0 s + a2 s^2: no curve at all (the crossing system is singular at every
  // frequency), but the region is simply empty, and says why.
  const auto r = stabgeom_cli({"region", "--plane", "a0,a2", "--coeffs", "_,0,_", "--json"});
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["empty"] == true);
  const auto text = stabgeom_cli({"region", "--plane", "a0,a2", "--coeffs", "_,0,_"});
  CHECK(text.out.find("empty: the coefficient of s^1 is 0 for every point") != std::string::npos);
  // A section that is degenerate for another reason still says so.
  const auto dependent = stabgeom_cli({"region", "--section", "1;1;2"});
  CHECK(dependent.exit_code == 2);
}

TEST_CASE("stabgeom region --json reports the exact topology of a coefficient plane", "[cli][region]") {
  // n = 4, a2 = a3 = a4 = 1: 0 < a0 < a1 - a1^2, one bounded component.
  const auto r = stabgeom_cli({"region", "--plane", "a0,a1", "--coeffs", "_,_,1,1,1", "--json"});
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["empty"] == false);
  CHECK(j["components"] == 1);
  CHECK(j["unbounded"] == false);
  CHECK(j["convex"] == true);  // decided exactly from the boundary structure
  CHECK(j["convexity"]["strength"] == "exact");
  CHECK(j["convexity"]["undecided_corners"] == 0);
  // The polygon: vertices on the boundary, area below the exact 1/6 (a parabolic
  // segment: the integral of a0 da1 = x - x^2 over x in (0, 1)) and close to it.
  REQUIRE(j["polygons"].size() == 1);
  CHECK(j["polygons"][0]["vertices_on_boundary"] == true);
  CHECK(j["area"].get<double>() < 1.0 / 6);
  CHECK(j["area"].get<double>() == Approx(1.0 / 6).epsilon(1e-3));
  CHECK(j["certificate"]["kind"] == "stable-witnesses");
  CHECK(j["bbox"]["strength"] == "exact");
  CHECK(j["sup"]["k1"]["value"] == Approx(0.25));
  CHECK(j["sup"]["k2"]["value"] == Approx(1.0));
  // The witness re-checks as stable with the printed command.
  const std::string recheck = j["certificate"]["components"][0]["recheck"];
  std::vector<std::string> args;
  std::istringstream words(recheck.substr(std::string("stabgeom ").size()));
  for (std::string w; words >> w;) args.push_back(w);
  args.insert(args.begin() + 1, "--json");
  const auto h = stabgeom_cli(args);
  REQUIRE(h.exit_code == 0);
  CHECK(nlohmann::json::parse(h.out)["stable"] == true);
}

TEST_CASE("stabgeom region certifies non-convexity and counts two components", "[cli][region]") {
  const auto r = stabgeom_cli({"region", "--section", "0;1,0,1;0,1", "--json"});
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["components"] == 2);
  CHECK(j["unbounded"] == true);
  CHECK(j["bbox"].is_null());
  CHECK(j["convex"] == false);
  CHECK(j["convexity"]["strength"] == "exact");  // two components
  CHECK(j["area"].is_null());
  CHECK(j["convexity"]["certificate"]["unstable_between"] == nlohmann::json::array({"0", "0"}));
}

TEST_CASE("stabgeom region says empty with its certificate", "[cli][region]") {
  const auto r = stabgeom_cli({"region", "--plane", "a0,a1", "--coeffs", "_,_,0,1", "--json"});
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["empty"] == true);
  CHECK(j["components"] == 0);
  CHECK(j["certificate"]["kind"] == "no-stable-face");
}

TEST_CASE("stabgeom region --svg writes a plot with the curve and the region", "[cli][region]") {
  const std::string path = "region_test_plot.svg";
  std::remove(path.c_str());
  const auto r = stabgeom_cli({"region", "--plane", "a0,a1", "--coeffs", "_,_,60,54,28,8,1", "--svg", path});
  REQUIRE(r.exit_code == 0);
  std::ifstream in(path);
  REQUIRE(in);
  const std::string svg((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  CHECK(svg.rfind("<svg ", 0) == 0);
  CHECK(svg.find("class=\"dcurve\"") != std::string::npos);
  CHECK(svg.find("class=\"region\"") != std::string::npos);
  CHECK(svg.find("class=\"witness\"") != std::string::npos);
  CHECK(svg.find(">a0</text>") != std::string::npos);
  // Same input, same bytes.
  const std::string again = "region_test_plot_again.svg";
  REQUIRE(stabgeom_cli({"region", "--plane", "a0,a1", "--coeffs", "_,_,60,54,28,8,1", "--svg", again}).exit_code == 0);
  std::ifstream in2(again);
  const std::string svg2((std::istreambuf_iterator<char>(in2)), std::istreambuf_iterator<char>());
  CHECK(svg == svg2);
}

TEST_CASE("stabgeom region rejects bad input with exit code 2", "[cli][region][errors]") {
  check_bad_input({"region", "--plane", "a1,a1", "--coeffs", "1,2,3"},
                  "--plane: the first index must be the lower one (read \"a1,a1\"; expected ai,aj with i < j) [bad-plane]");
  check_bad_input({"region", "--plane", "a0,a5", "--coeffs", "_,1,2"},
                  "plane: the plane must name two different coefficients of the polynomial, lower first (read "
                  "\"a0,a5\"; expected ai,aj with 0 <= i < j <= 2) [bad-plane]");
  check_bad_input({"region", "--plane", "a0,a1", "--coeffs", "_,_,x,1"},
                  "--coeffs c2: unexpected character 'x' (read \"x\"; expected an exact rational such as -7, 3/2, "
                  "0.125, .5, 1e-3 or 2.5e+4) [bad-number]");
  check_bad_input({"region", "--section", "1;2"},
                  "--section: a section has three polynomials (read \"1;2\"; expected \"p0;p1;p2\", each c0,c1,...) "
                  "[bad-section]");
  check_bad_input({"region", "--section", "1;1,1;2,2"},
                  "section: p1 and p2 are linearly dependent, so the section is not 2-D (expected linearly "
                  "independent p1 and p2) [degenerate-section]");
  check_bad_input({"region", "--coeffs", "1,2"},
                  "region: give exactly one of --plane and --section (expected --plane ai,aj --coeffs ... or "
                  "--section \"p0;p1;p2\") [bad-usage]");
  // Nothing half-written: a failing run leaves no SVG behind.
  const std::string path = "region_test_never.svg";
  std::remove(path.c_str());
  CHECK(stabgeom_cli({"region", "--section", "1;2", "--svg", path}).exit_code == 2);
  CHECK_FALSE(std::ifstream(path).good());
}

TEST_CASE("stabgeom region --gamma: the Γ-region's JSON, its witnesses' re-checks, and bad Γs", "[cli][region][gamma]") {
  // The sector region of s^2 + a1 s + a0 with mu = 1: a0 > 0, a1 > 0, 2 a1^2 > 4 a0.
  const auto r = stabgeom_cli({"region", "--plane", "a0,a1", "--coeffs", "_,_,1", "--gamma", "sector:1", "--json"});
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["gamma"] == "sector:1");
  CHECK(j["gamma_region"] == "Re s < 0 and |Im s| < 1 |Re s|");
  CHECK(j["components"] == 1);
  CHECK(j["convex"] == false);
  CHECK(j["convexity"]["strength"] == "exact");  // decided from the boundary, with a certificate
  // Every printed re-check runs and says what the region says.
  const auto& cert = j["convexity"]["certificate"];
  for (const char* key : {"recheck_stable_p", "recheck_stable_q", "recheck_unstable"}) {
    const std::string line = cert[key];
    INFO(line);
    CHECK(line.find("--gamma sector:1 ") != std::string::npos);
    auto words = stabgeom_args(line);
    words.insert(words.begin() + 1, "--json");
    const auto check = stabgeom_cli(words);
    REQUIRE(check.exit_code == 0);
    CHECK(nlohmann::json::parse(check.out)["stable"] == (std::string(key) != "recheck_unstable"));
  }
  // The default is the imaginary axis, and says so.
  const auto h = stabgeom_cli({"region", "--plane", "a0,a1", "--coeffs", "_,_,1", "--json"});
  CHECK(nlohmann::json::parse(h.out)["gamma"] == "hurwitz");
  check_bad_input({"region", "--plane", "a0,a1", "--coeffs", "_,_,1", "--gamma", "sector:0"},
                  "--gamma: the sector's slope MU must be positive (read \"sector:0\"; expected hurwitz, shift:SIGMA, "
                  "sector:MU (MU > 0) or disc:C,R (R > 0), exact rationals) [bad-gamma]");
  check_bad_input({"hurwitz", "--gamma", "circle:1", "1", "1"},
                  "--gamma: an unknown root region (read \"circle:1\"; expected hurwitz, shift:SIGMA, sector:MU (MU > 0) "
                  "or disc:C,R (R > 0), exact rationals) [bad-gamma]");
  // hurwitz --gamma: the counts stay about the axis, `stable` is about Γ's region.
  const auto q = stabgeom_cli({"hurwitz", "--json", "--gamma", "disc:0,1", "--", "-1/4", "0", "1"});
  REQUIRE(q.exit_code == 0);
  const auto k = nlohmann::json::parse(q.out);
  CHECK(k["stable"] == true);
  CHECK(k["hurwitz"] == false);
  CHECK(k["rhp"] == 1);
}

TEST_CASE("stabgeom region --png renders the plot, or fails without writing", "[cli][region]") {
  const std::string path = "region_test_plot.png";
  std::remove(path.c_str());
  const auto r = stabgeom_cli({"region", "--plane", "a0,a1", "--coeffs", "_,_,1", "--gamma", "disc:0,1", "--png", path});
  REQUIRE(r.exit_code == 0);
  std::ifstream in(path, std::ios::binary);
  std::string head(8, '\0');
  REQUIRE(in.read(head.data(), 8));
  CHECK(head == "\x89PNG\r\n\x1a\n");
  // Without rsvg-convert on the PATH: cannot-write, exit 2, no file.
  const std::string never = "region_test_never.png";
  std::remove(never.c_str());
  const auto bad = run("/usr/bin/env", {"PATH=/nonexistent", STABGEOM_EXE, "region", "--plane", "a0,a1", "--coeffs", "_,_,1",
                                        "--png", never});
  CHECK(bad.exit_code == 2);
  CHECK(bad.err.find("[cannot-write]") != std::string::npos);
  CHECK_FALSE(std::ifstream(never).good());
}

TEST_CASE("stabgeom curve --json lists the special points of the D-curve", "[cli][curve]") {
  // n = 4: the parabola (a0, a1) = (x - x^2, x): no double point, no cusp, no inflection,
  // one vertical tangent (its vertex) at x = 1/2.
  const auto r = stabgeom_cli({"curve", "--plane", "a0,a1", "--coeffs", "_,_,1,1,1", "--json"});
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["self_intersections"].empty());
  CHECK(j["overlap"] == false);
  CHECK(j["cusps"].empty());
  CHECK(j["inflections"].empty());
  REQUIRE(j["vertical_tangents"].size() == 1);
  CHECK(j["vertical_tangents"][0]["x"]["value"] == Approx(0.5));
  CHECK(j["vertical_tangents"][0]["location"] == "boundary");  // the vertex M1 bounds the region
  CHECK(j["curve"]["a0"] == "(x - x^2) / (1)");
}

TEST_CASE("curve and region print the same bytes in every run, whatever the addresses", "[cli][curve]") {
  // n = 16, a2..an of (s + 1)^16: a double point, whose enclosures once were the kernel's
  // current isolating intervals, and vertices printed from its current approximations.
  // Both depend on the order of earlier refinements, which followed the addresses: five
  // runs printed three different outputs. Each run is a new process (new addresses);
  // the sanitizer pass (whose allocator moves the addresses too) compares two.
  const std::string coeffs = "_,_,120,560,1820,4368,8008,11440,12870,11440,8008,4368,1820,560,120,16,1";
  for (const char* command : {"curve", "region"}) {
    INFO(command);
    const auto first = stabgeom_cli({command, "--plane", "a0,a1", "--coeffs", coeffs, "--json"});
    REQUIRE(first.exit_code == 0);
    for (int run = 0; run < stabgeom::test::scaled(2); ++run) CHECK(stabgeom_cli({command, "--plane", "a0,a1", "--coeffs", coeffs, "--json"}).out == first.out);
  }
}

TEST_CASE("stabgeom curve locates special points relative to the region", "[cli][curve]") {
  // n = 5, a2 = a3 = 10, a4 = 5, a5 = 1: a0 = 10x - 5x^2, a1 = 10x - x^2. The region is
  // bounded by the arc x in (0, 2); the horizontal tangent at x = 5 lies beyond it.
  const auto r = stabgeom_cli({"curve", "--plane", "a0,a1", "--coeffs", "_,_,10,10,5,1", "--json"});
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  REQUIRE(j["vertical_tangents"].size() == 1);
  REQUIRE(j["horizontal_tangents"].size() == 1);
  CHECK(j["vertical_tangents"][0]["location"] == "boundary");
  CHECK(j["horizontal_tangents"][0]["location"] == "outside");
}

TEST_CASE("stabgeom curve --parametric analyses any rational curve", "[cli][curve]") {
  // The nodal cubic (t^2 - 1, t^3 - t): one double point at t = -1, 1 (the origin), no cusp.
  const auto r = stabgeom_cli({"curve", "--parametric", "-1,0,1;0,-1,0,1", "--range", "-2,2", "--json"});
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  REQUIRE(j["self_intersections"].size() == 1);
  const auto& p = j["self_intersections"][0];
  CHECK(p["t1"] == Approx(-1));
  CHECK(p["t2"] == Approx(1));
  CHECK(p["location"].is_null());  // no region for a free curve
  CHECK(p["t1_plus_t2"]["value"] == Approx(0).margin(1e-12));
  CHECK(j["cusps"].empty());
  // The semicubical parabola (t^2, t^3) has its cusp at t = 0; (t, t^2) / (1 + t^2) is
  // a rational-function curve.
  const auto c = stabgeom_cli({"curve", "--parametric", "0,0,1;0,0,0,1", "--range", "-1,1", "--json"});
  REQUIRE(c.exit_code == 0);
  CHECK(nlohmann::json::parse(c.out)["cusps"].size() == 1);
  const auto q = stabgeom_cli({"curve", "--parametric", "0,1;0,0,1;1,0,1", "--range", "0,inf", "--json"});
  REQUIRE(q.exit_code == 0);
  CHECK(nlohmann::json::parse(q.out)["poles"].empty());
}

TEST_CASE("stabgeom curve --parametric rejects bad curves and ranges", "[cli][curve][errors]") {
  check_bad_input({"curve", "--parametric", "0,1;0,0,1"},
                  "--parametric: --parametric needs --range (read \"0,1;0,0,1\"; expected --range lo,hi (hi may be "
                  "inf)) [bad-usage]");
  check_bad_input({"curve", "--parametric", "0,1;0,0,1", "--range", "1,1"},
                  "--range: the range is empty or inverted (read \"1,1\"; expected lo < hi) [bad-range]");
  check_bad_input({"curve", "--parametric", "0,1;0,0,1;0", "--range", "0,1"},
                  "--parametric D: the denominator is the zero polynomial (read \"0\"; expected a non-zero D) "
                  "[zero-denominator]");
  check_bad_input({"curve", "--parametric", "1;2", "--range", "0,1"},
                  "--parametric: the curve is a single point (read \"1;2\"; expected X / D or Y / D not constant) "
                  "[degenerate-curve]");
  check_bad_input({"curve", "--parametric", "0,1", "--range", "0,1"},
                  "--parametric: a curve has two or three polynomials (read \"0,1\"; expected \"X;Y\" or \"X;Y;D\", "
                  "each c0,c1,...) [bad-curve]");
  check_bad_input({"curve", "--parametric", "0,1;0,x", "--range", "0,1"},
                  "--parametric Y c1: unexpected character 'x' (read \"x\"; expected an exact rational such as -7, "
                  "3/2, 0.125, .5, 1e-3 or 2.5e+4) [bad-number]");
}

TEST_CASE("stabgeom curve reports inflections with isolating intervals", "[cli][curve]") {
  // n = 6, a2..a6 = 1, 3, 1, 1, 1: a0 = x - x^2 + x^3, a1 = 3x - x^2, so
  // w = a0' a1'' - a1' a0'' = -2(1 - 2x + 3x^2) - (3 - 2x)(6x - 2) = 6x^2 - 18x + 4,
  // with two positive simple roots (9 ± sqrt 57) / 6.
  const auto r = stabgeom_cli({"curve", "--plane", "a0,a1", "--coeffs", "_,_,1,3,1,1,1", "--json"});
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["inflections"].size() == 2);
  for (const auto& p : j["inflections"]) CHECK(p["x"]["interval"].size() == 2);
  CHECK(j["arc_curvature_signs"].size() == 3);
}

TEST_CASE("stabgeom curve rejects a section without a D-curve", "[cli][curve][errors]") {
  check_bad_input({"curve", "--plane", "a0,a2", "--coeffs", "_,1,_,1"},
                  "curve: this section has no D-curve: its boundary is made of lines only (expected a section "
                  "whose crossing system is not singular at every frequency) [no-curve]");
}

TEST_CASE("stabgeom list --json lists every claim with its id", "[cli][claims]") {
  const auto r = stabgeom_cli({"list", "--json"});
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  REQUIRE(j.is_array());
  CHECK(j.size() >= 20);
  bool stodola = false;
  for (const auto& c : j) {
    CHECK(c["id"].is_string());
    CHECK(c["statement"].is_string());
    stodola = stodola || c["id"] == "nik23.stodola";
  }
  CHECK(stodola);
}

TEST_CASE("stabgeom check decides a claim at one point, with witnesses", "[cli][claims]") {
  // s^3 + s^2 + s + 2 has positive coefficients and is unstable: the printed Stodola
  // criterion fails there.
  const auto r = stabgeom_cli({"check", "nik23.stodola", "--params", "n=3,a[0]=2,a[1]=1,a[2]=1", "--json"});
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["hypothesis"] == "true");
  CHECK(j["conclusion"] == "false");
  CHECK(j["violated"] == true);
  CHECK(j["witnesses"][0]["recheck"] == "stabgeom hurwitz -- 2 1 1 1");
  check_bad_input({"check", "nik99.nothing", "--params", "a=1"},
                  "check: no such claim in the catalogue (read \"nik99.nothing\"; expected an id from `stabgeom list`) "
                  "[unknown-claim]");
  check_bad_input({"check", "nik22.n5.lemma2.necessary", "--params", "a2=2"},
                  "--params: the parameter is missing (read \"a3\"; expected a value in [1/16, 16]) [bad-params]");
}

TEST_CASE("stabgeom verify refutes with a certificate that check reproduces", "[cli][claims]") {
  const auto r = stabgeom_cli({"verify", "nik22.n5.lemma2.necessary", "nik22.n5.mu2", "--seed", "3", "--budget", "50",
                               "--json"});
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["seed"] == 3);
  CHECK(j["budget"] == 50);
  REQUIRE(j["claims"].size() == 2);
  const auto& refuted = j["claims"][0];
  CHECK(refuted["id"] == "nik22.n5.lemma2.necessary");
  CHECK(refuted["verdict"] == "refuted");
  CHECK(refuted["corrected_by"] == "nik22.n5.lemma2.corrected");
  const auto& confirmed = j["claims"][1];
  CHECK(confirmed["verdict"] == "confirmed");
  // mu2 (a data claim): proved by z3, the proof read from the committed store (whose input
  // has the digest of the part's input now), or proved live within the default effort.
  CHECK(confirmed["strength"] == "proved");
  CHECK(confirmed["backend"].get<std::string>().rfind("z3 ", 0) == 0);
  if (confirmed.contains("stored_proof")) {
    CHECK(confirmed["stored_proof"]["rerun"].get<std::string>().rfind("z3 reports/generated/proofs/claims/", 0) == 0);
    CHECK(confirmed["stored_proof"]["digest"].get<std::string>().rfind("sha256:", 0) == 0);
  } else {
    CHECK(confirmed["rlimit"].get<long>() > 0);
  }
  // The re-check command, run as printed, reports the violation.
  const std::string cmd = refuted["certificate"]["recheck"];
  std::vector<std::string> args;
  std::istringstream words(cmd.substr(std::string("stabgeom ").size()));
  for (std::string w; words >> w;) args.push_back(w);
  args.push_back("--json");
  const auto c = stabgeom_cli(args);
  REQUIRE(c.exit_code == 0);
  CHECK(nlohmann::json::parse(c.out)["violated"] == true);
  // Same seed and budget: the same bytes.
  CHECK(stabgeom_cli({"verify", "nik22.n5.lemma2.necessary", "nik22.n5.mu2", "--seed", "3", "--budget", "50", "--json"})
            .out == r.out);
}

TEST_CASE("stabgeom verify rejects bad usage", "[cli][claims][errors]") {
  check_bad_input({"verify"}, "verify: give claim ids or --all, not both and not neither (expected verify CLAIM..., "
                              "verify --all, or verify --claims FILE...) [bad-usage]");
  check_bad_input({"verify", "nik23.stodola", "--budget", "0"},
                  "--budget: out of range (read \"0\"; expected 1 <= N <= 1000000) [bad-usage]");
}

TEST_CASE("stabgeom verify --method chooses the engine and checks its options", "[cli][claims]") {
  const auto s = stabgeom_cli({"verify", "nik23.kuznetsov-nikolaev", "--budget", "10", "--json"});
  REQUIRE(s.exit_code == 0);
  const auto js = nlohmann::json::parse(s.out);
  CHECK(js["method"] == "search");
  CHECK(js["claims"][0]["method"] == "search");
  CHECK(js["claims"][0]["evaluations"].get<long>() >= 100);
  const auto r = stabgeom_cli({"verify", "nik23.kuznetsov-nikolaev", "--budget", "10", "--method", "random", "--json"});
  REQUIRE(r.exit_code == 0);
  CHECK(nlohmann::json::parse(r.out)["claims"][0]["method"] == "random");
  // One thread or two: the same bytes.
  CHECK(stabgeom_cli({"verify", "nik23.kuznetsov-nikolaev", "--budget", "10", "--threads", "1", "--json"}).out == s.out);
  CHECK(stabgeom_cli({"verify", "nik23.kuznetsov-nikolaev", "--budget", "10", "--threads", "2", "--json"}).out == s.out);
  check_bad_input({"verify", "nik23.stodola", "--method", "magic"},
                  "--method: no such method (read \"magic\"; expected search (the default) or random) [bad-usage]");
  check_bad_input({"verify", "nik23.stodola", "--threads", "-1"},
                  "--threads: out of range (read \"-1\"; expected 0 (all cores) <= N <= 256) [bad-usage]");
}

TEST_CASE("stabgeom verify --checkpoint resumes without changing the result", "[cli][claims]") {
  const std::string path = "verify_checkpoint_test.json";
  std::remove(path.c_str());
  const std::vector<std::string> both{"verify", "nik23.stodola", "nik22.n5.lemma2.necessary", "--budget", "20"};
  const auto fresh = stabgeom_cli(both);
  REQUIRE(fresh.exit_code == 0);
  // A first run judges one claim; the second resumes and judges the other.
  REQUIRE(stabgeom_cli({"verify", "nik23.stodola", "--budget", "20", "--checkpoint", path}).exit_code == 0);
  auto resumed_args = both;
  resumed_args.insert(resumed_args.end(), {"--checkpoint", path});
  const auto resumed = stabgeom_cli(resumed_args);
  REQUIRE(resumed.exit_code == 0);
  CHECK(resumed.out == fresh.out);
  // Other options: refused, the checkpoint untouched.
  check_bad_input({"verify", "nik23.stodola", "--budget", "21", "--checkpoint", path},
                  "--checkpoint: the checkpoint was written with other options ({\"seed\":1,\"budget\":20,\"method\":"
                  "\"search\",\"prove_effort\":1000000}) (read \"" + path + "\"; expected the same --seed, --budget and --method, or a new path) "
                  "[bad-checkpoint]");
  {
    std::ofstream bad(path);
    bad << "{not json";
  }
  const auto b = stabgeom_cli({"verify", "nik23.stodola", "--checkpoint", path});
  CHECK(b.exit_code == 2);
  CHECK(b.out.empty());
  CHECK(b.err.find("[bad-checkpoint]") != std::string::npos);
  std::remove(path.c_str());
}

TEST_CASE("stabgeom check --expect gives the exit codes users' CI acts on", "[cli][claims][exit-codes]") {
  // s^3 + s^2 + s + 2: positive coefficients, unstable: the printed Stodola claim is violated.
  const std::vector<std::string> violated{"check", "nik23.stodola", "--params",
                                          "n=3,a[0]=2,a[1]=1,a[2]=1"};
  auto with = [](std::vector<std::string> a, const std::string& expect) {
    a.insert(a.end(), {"--expect", expect});
    return a;
  };
  CHECK(stabgeom_cli(violated).exit_code == 0);  // no expectation: it ran
  CHECK(stabgeom_cli(with(violated, "violated")).exit_code == 0);
  const auto mismatch = stabgeom_cli(with(violated, "holds"));
  CHECK(mismatch.exit_code == 1);
  CHECK(mismatch.out.find("expected: holds => NOT matched") != std::string::npos);
  // s^3 + 2 s^2 + 2 s + 1 is stable: the claim holds there.
  const std::vector<std::string> holds{"check", "nik23.stodola", "--params", "n=3,a[0]=1,a[1]=2,a[2]=2"};
  CHECK(stabgeom_cli(with(holds, "holds")).exit_code == 0);
  CHECK(stabgeom_cli(with(holds, "violated")).exit_code == 1);
  // B has nothing to decide: inconclusive, exit 3.
  CHECK(stabgeom_cli({"check", "nik22.n6.control-points.B", "--params", "a4=2", "--expect", "holds"}).exit_code == 3);
  // Bad input: 2.
  check_bad_input(with(violated, "maybe"), "--expect: no such expectation (read \"maybe\"; expected holds or violated) "
                                           "[bad-usage]");
  auto json_args = with(violated, "violated");
  json_args.push_back("--json");
  const auto r = stabgeom_cli(json_args);
  REQUIRE(r.exit_code == 0);
  const auto k = nlohmann::json::parse(r.out);
  CHECK(k["expected"] == "violated");
  CHECK(k["matched"] == true);
}

TEST_CASE("stabgeom verify --out writes the report, the same bytes on every run", "[cli][report]") {
  const std::string a = "report_test_a", b = "report_test_b";
  const std::vector<std::string> args{"verify", "nik23.stodola", "nik22.n4.parabola", "nik22.n6.control-points.B",
                                      "--budget", "20", "--out"};
  auto run_to = [&](const std::string& dir) {
    auto v = args;
    v.push_back(dir);
    return stabgeom_cli(v);
  };
  REQUIRE(run_to(a).exit_code == 0);  // verify exits 0 whatever the verdicts
  REQUIRE(run_to(b).exit_code == 0);
  auto slurp = [](const std::string& path, bool drop_volatile) {
    std::ifstream in(path);
    std::string s, line;
    while (std::getline(in, line))
      if (!drop_volatile || line.find("data-volatile") == std::string::npos) s += line + "\n";
    return s;
  };
  for (const std::string f : {"/index.html", "/report.json", "/claims/nik23.stodola.md", "/claims/nik22.n4.parabola.svg"}) {
    INFO(f);
    const std::string x = slurp(a + f, true);
    CHECK_FALSE(x.empty());
    CHECK(x == slurp(b + f, true));
  }
  const auto report = nlohmann::json::parse(slurp(a + "/report.json", false));
  CHECK(report["schema"] == "stabgeom-report/1");
  REQUIRE(report["claims"].size() == 3);
  CHECK(report["claims"][0]["id"] == "nik23.stodola");
  CHECK(report["claims"][0]["verdict"] == "refuted");
  CHECK(report["claims"][0]["rerun"] == "stabgeom verify nik23.stodola --seed 1 --budget 20");
  CHECK(report["claims"][1]["plot"] == "nik22.n4.parabola.svg");
  CHECK(report["claims"][1].contains("representative"));
  const auto record = nlohmann::json::parse(slurp(a + "/run.json", false));
  CHECK(record["seed"] == 1);
  CHECK(record["budget"] == 20);
  CHECK(record["claims"].size() == 3);
  CHECK(record["ranks"] == 1);
  // One unit per part of nik23.stodola (n = 1 … 8), one per other claim.
  REQUIRE(record["units"].size() == 10);
  CHECK(record["units"][0]["claim"] == "nik23.stodola");
  CHECK(record["units"][0]["part"] == "n = 1");
  CHECK(record["units"][8]["part"] == "");
  CHECK(record.contains("git_hash"));
  CHECK(record["libraries"].contains("cgal"));
  const std::string junit = slurp(a + "/junit.xml", false);
  CHECK(junit.find("tests=\"3\" failures=\"1\" skipped=\"1\"") != std::string::npos);
  const std::string page = slurp(a + "/index.html", false);
  CHECK(page.find("<svg") != std::string::npos);
  CHECK(page.find("stabgeom check nik23.stodola --params") != std::string::npos);
  // An unwritable place: exit 2, and nothing of the report left behind.
  const auto bad = stabgeom_cli({"verify", "nik23.stodola", "--budget", "5", "--out", "/proc/stabgeom-report"});
  CHECK(bad.exit_code == 2);
  CHECK(bad.err.find("[cannot-write]") != std::string::npos);
  std::filesystem::remove_all(a);
  std::filesystem::remove_all(b);
}

TEST_CASE("the docs' report excerpts are copied from the committed report", "[cli][readme][report]") {
  // A fenced block whose first line is "# <claim id>" quotes reports/generated/catalogue/claims/<id>.md:
  // each of its non-empty lines must be a line of that page.
  int quoted = 0;
  for (const std::string& doc : doc_pages()) {
  std::ifstream in(doc);
  REQUIRE(in);
  std::string line, id;
  bool in_block = false, first = false;
  while (std::getline(in, line)) {
    if (line.rfind("```", 0) == 0) {
      in_block = !in_block, first = in_block, id.clear();
      continue;
    }
    if (!in_block) continue;
    if (first) {
      first = false;
      if (line.rfind("# ", 0) == 0 && stabgeom_cli({"list"}).out.find("\n" + line.substr(2) + "  ") != std::string::npos)
        id = line.substr(2);
    }
    if (id.empty() || line.empty()) continue;
    std::ifstream page(std::string(STABGEOM_REPORTS) + "/claims/" + id + ".md");
    REQUIRE(page);
    std::string l;
    bool found = false;
    while (!found && std::getline(page, l)) found = l == line;
    INFO(doc << ": " << id << ": " << line);
    CHECK(found);
    ++quoted;
  }
  }
  CHECK(quoted >= 8);
}

// The rows of the markdown table under `header` in the file: first column -> second.
std::map<std::string, std::string> table_in(const std::string& path, const std::string& header) {
  std::ifstream in(path);
  std::map<std::string, std::string> table;
  bool in_table = false;  // the rows after the header, up to the first other line
  for (std::string line; std::getline(in, line);) {
    if (line == header) {
      in_table = true;
      continue;
    }
    if (line == "|---|---|") continue;
    if (in_table && line.rfind("| ", 0) != 0) in_table = false;
    if (!in_table) continue;
    const auto mid = line.find(" | ", 2);
    std::string key = line.substr(2, mid - 2);
    if (key.size() > 2 && key.front() == '`') key = key.substr(1, key.size() - 2);
    table[key] = line.substr(mid + 3, line.rfind(" |") - mid - 3);
  }
  return table;
}

TEST_CASE("the verdict tables are the committed report's", "[cli][readme][report]") {
  // A drift guard on generated text (tools/regenerate.sh writes both tables): it catches a
  // forgotten regeneration, never a wrong verdict.
  std::ifstream report_file(std::string(STABGEOM_REPORTS) + "/report.json");
  REQUIRE(report_file);
  const auto report = nlohmann::json::parse(report_file);
  std::map<std::string, std::string> expected, counts;
  for (const auto& c : report["claims"]) {
    const std::string label =
        c["verdict"].get<std::string>() + (c.contains("strength") ? " (" + c["strength"].get<std::string>() + ")" : "");
    expected[c["id"].get<std::string>()] = label;
    counts[label] = std::to_string(std::stoi(counts.count(label) ? counts[label] : "0") + 1);
  }
  CHECK(table_in(std::string(STABGEOM_SOURCE_DIR) + "/docs/verdicts.md", "| claim | verdict |") == expected);
  CHECK(table_in(STABGEOM_README, "| verdict | claims |") == counts);
}

TEST_CASE("stabgeom check FILE judges claim files and exits by their expectations", "[cli][claim-files][exit-codes]") {
  const std::string dir = STABGEOM_EXAMPLES;
  const auto ok = stabgeom_cli({"check", dir + "/n3_wedge.toml", dir + "/stodola_cubic.toml", "--budget", "20", "--no-prove"});
  CHECK(ok.exit_code == 0);
  CHECK(ok.out.find("example.n3.wedge: confirmed (exact-instances) — as expected") != std::string::npos);
  // By default the decision procedure is asked too, within its deterministic effort.
  const auto proved = stabgeom_cli({"check", dir + "/n3_wedge.toml", "--budget", "20"});
  CHECK(proved.exit_code == 0);
  CHECK(proved.out.find("example.n3.wedge: confirmed (proved) — as expected") != std::string::npos);
  CHECK(ok.out.find("example.stodola.cubic: refuted — as expected") != std::string::npos);
  CHECK(ok.out.find("re-check: stabgeom check " + dir + "/stodola_cubic.toml --params ") != std::string::npos);
  auto write = [](const std::string& path, const std::string& text) {
    std::ofstream out(path);
    out << text;
  };
  const std::string body = "statement = \"s\"\n[parameters]\na = [\"0\", \"1\"]\n[polynomial]\ncoefficients = [\"a\", 1]\n";
  write("cli_expect_wrong.toml", "id = \"t.wrong\"\nexpect = \"confirmed\"\n" + body + "[claim]\nconclusion = \"stable\"\n");
  write("cli_expect_never.toml",
        "id = \"t.never\"\nexpect = \"confirmed\"\n" + body + "[claim]\nhypotheses = \"a > 2\"\nconclusion = \"stable\"\n");
  write("cli_bad.toml", "id = \"t.bad\"\n" + body + "[claim]\nconclusion = \"stabel\"\n");
  CHECK(stabgeom_cli({"check", "cli_expect_wrong.toml", "--budget", "10"}).exit_code == 1);   // refuted, expected confirmed
  // The hypothesis never holds: sampling cannot say more than inconclusive; z3 proves it (vacuously).
  CHECK(stabgeom_cli({"check", "cli_expect_never.toml", "--budget", "10", "--no-prove"}).exit_code == 3);
  CHECK(stabgeom_cli({"check", "cli_expect_never.toml", "cli_expect_wrong.toml", "--budget", "10", "--no-prove"}).exit_code == 3);
  CHECK(stabgeom_cli({"check", "cli_expect_never.toml", "--budget", "10"}).exit_code == 0);
  // --expect VERDICT overrides the files' expectation (docs/ci.md: a user's CI job).
  CHECK(stabgeom_cli({"check", "cli_expect_wrong.toml", "--budget", "10", "--expect", "refuted"}).exit_code == 0);
  CHECK(stabgeom_cli({"check", dir + "/n3_wedge.toml", "--budget", "10", "--expect", "confirmed"}).exit_code == 0);
  CHECK(stabgeom_cli({"check", dir + "/n3_wedge.toml", "--budget", "10", "--expect", "refuted"}).exit_code == 1);
  check_bad_input({"check", dir + "/n3_wedge.toml", "--expect", "holds"},
                  "--expect: no such verdict for claim files (read \"holds\"; expected confirmed, refuted or inconclusive "
                  "(holds and violated are for --params)) [bad-usage]");
  const auto bad = stabgeom_cli({"check", dir + "/n3_wedge.toml", "cli_bad.toml"});
  CHECK(bad.exit_code == 2);
  CHECK(bad.out.empty());  // nothing is run when one file is bad
  CHECK(bad.err.rfind("stabgeom: cli_bad.toml:8:15: an unknown name \"stabel\"", 0) == 0);
  // verify --claims adds them to a run (and to a report).
  const auto v = stabgeom_cli({"verify", "--claims", dir + "/n3_wedge.toml", "--budget", "10", "--json"});
  REQUIRE(v.exit_code == 0);
  const auto j = nlohmann::json::parse(v.out);
  CHECK(j["claims"][0]["id"] == "example.n3.wedge");
  for (const char* f : {"cli_expect_wrong.toml", "cli_expect_never.toml", "cli_bad.toml"}) std::remove(f);
}

namespace {

// A command line as a POSIX shell splits it: words, with '...' and "..." quoting.
std::vector<std::string> shell_words(const std::string& line) {
  std::vector<std::string> words;
  std::string word;
  bool in_word = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (c == '\'' || c == '"') {
      const auto end = line.find(c, i + 1);
      REQUIRE(end != std::string::npos);
      word += line.substr(i + 1, end - i - 1), in_word = true, i = end;
    } else if (c == ' ') {
      if (in_word) words.push_back(word), word.clear(), in_word = false;
    } else {
      word += c, in_word = true;
    }
  }
  if (in_word) words.push_back(word);
  return words;
}

}  // namespace

TEST_CASE("every re-check command line the layers print runs as the CLI parses it", "[cli][commands]") {
  namespace cl = stabgeom::proofs::recheck;
  using stabgeom::proofs::Method;
  using stabgeom::Q;
  const std::vector<Q> cubic = {Q(1), Q(3), Q(3), Q(1)};  // (s + 1)^3
  std::vector<std::string> lines = {
      cl::hurwitz(cubic),
      cl::hurwitz(cubic, "sector:1/2"),
      cl::plane("region", cubic, 0, 1),
      cl::plane("curve", cubic, 0, 1),
      cl::section("region", cubic, std::vector<Q>{Q(1)}, std::vector<Q>{Q(0), Q(1)}),
      cl::parametric_curve(std::vector<Q>{Q(0), Q(1), Q(-1)}, std::vector<Q>{Q(0), Q(2), Q(-1)}, "0,inf"),
      cl::check("nik23.stodola", "n=3,a[0]=2,a[1]=1,a[2]=1"),
      cl::check("nik22.n5.lemma2.necessary", "a2=2,a3=1"),
      cl::check(std::string(STABGEOM_EXAMPLES) + "/n3_wedge.toml", "a0=1,a1=1"),
  };
  // Every method's rerun line, for a built-in claim and for a claim file.
  for (const Method m : {Method::random, Method::search, Method::prove}) {
    lines.push_back(cl::rerun("nik23.stodola", "", {m, 1, 5}));
    lines.push_back(cl::rerun("", std::string(STABGEOM_EXAMPLES) + "/midpoint_n2.toml", {m, 1, 5, false, 5}));
  }
  // The form with --prove --timeout (a claim whose parts z3 decides at once: with
  // nik23.stodola.corrected's ten parts at 5 s each this line alone took 46 s).
  lines.push_back(cl::rerun("nik23.stodola", "", {Method::search, 1, 5, true, 5}));
  for (const auto& line : lines) {
    INFO(line);
    const auto r = stabgeom_cli(stabgeom_args(line));
    INFO(r.err);
    CHECK(r.exit_code == 0);
    CHECK_FALSE(r.out.empty());
  }
}

TEST_CASE("the regression file holds every certificate of the committed report", "[cli][report][regression]") {
  // tools/regenerate.sh appends them; this keeps the two from drifting apart.
  std::ifstream report_file(std::string(STABGEOM_REPORTS) + "/report.json");
  REQUIRE(report_file);
  const auto report = nlohmann::json::parse(report_file);
  std::ifstream in(STABGEOM_REGRESSION_FILE);
  REQUIRE(in);
  std::set<std::string> known;
  for (std::string line; std::getline(in, line);) known.insert(line);
  int certificates = 0;
  for (const auto& c : report["claims"]) {
    if (!c.contains("certificate")) continue;
    auto words = shell_words(c["certificate"]["recheck"].get<std::string>());
    REQUIRE(words.size() >= 3);
    const std::string params = words.size() >= 5 && words[3] == "--params" ? words[4] : "";
    INFO(c["id"]);
    CHECK(known.count(c["id"].get<std::string>() + " " + params) == 1);
    ++certificates;
  }
  CHECK(certificates >= 10);
}

TEST_CASE("stabgeom prove: the JSON contract, the solver inputs in --out, bad usage", "[cli][prove]") {
  const std::string dir = STABGEOM_EXAMPLES;
  const auto r = stabgeom_cli({"prove", dir + "/routh_hurwitz_n3.toml", dir + "/midpoint_n3.toml", "nik23.stodola", "--json"});
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  REQUIRE(j["claims"].size() == 3);
  const auto& rh = j["claims"][0];
  CHECK(rh["id"] == "example.routh-hurwitz.n3");
  CHECK(rh["verdict"] == "confirmed");
  CHECK(rh["strength"] == "proved");
  CHECK(rh["backend"].get<std::string>().rfind("z3 ", 0) == 0);
  CHECK((rh["encoding"] == "lienard-chipart" || rh["encoding"] == "routh"));
  CHECK(rh["seconds"].is_number());
  CHECK(rh["parts"].size() == 2);
  for (const auto& part : rh["parts"]) {  // each re-checked by the other encoding and by QEPCAD B
    REQUIRE(part["agreed_by"].size() == (part["label"] == "=>" ? 3u : 2u));
    CHECK(part["agreed_by"][0].get<std::string>().find("(routh)") != std::string::npos);
    CHECK(part["agreed_by"][1].get<std::string>().rfind("qepcad B 1.74", 0) == 0);
  }
  // "=>" (stable => a0 < a1 a2) also by the Hermite certificate, over P's root gaps.
  CHECK(rh["parts"][0]["agreed_by"][2] == "Hermite certificate");
  const auto& mid = j["claims"][1];
  CHECK(mid["verdict"] == "refuted");
  CHECK(mid["certificate"]["violated"] == true);
  const auto& stodola = j["claims"][2];  // a degree family: per degree, with its back-end
  CHECK(stodola["verdict"] == "refuted");
  REQUIRE(stodola["degrees"].size() == 8);
  CHECK(stodola["degrees"][0]["n"] == 1);
  CHECK(stodola["degrees"][0]["strength"] == "proved");
  CHECK(stodola["degrees"][2]["verdict"] == "refuted");
  CHECK(stodola["degrees"][2]["backend"].get<std::string>().rfind("z3 ", 0) == 0);
  // --out: the report, and each part's solver input with the command that reruns it.
  const std::string out = "cli_prove_report";
  std::filesystem::remove_all(out);
  REQUIRE(stabgeom_cli({"prove", dir + "/midpoint_n2.toml", "--out", out}).exit_code == 0);
  std::ifstream smt2(out + "/claims/example.midpoint.n2.lienard-chipart.smt2");
  REQUIRE(smt2);
  const std::string input((std::istreambuf_iterator<char>(smt2)), std::istreambuf_iterator<char>());
  CHECK(input.find("; rerun without stabgeom: z3 example.midpoint.n2.lienard-chipart.smt2") != std::string::npos);
  CHECK(input.find("(check-sat-using qfnra-nlsat)") != std::string::npos);
  std::ifstream qepcad(out + "/claims/example.midpoint.n2.lienard-chipart.qepcad");
  REQUIRE(qepcad);
  const std::string q((std::istreambuf_iterator<char>(qepcad)), std::istreambuf_iterator<char>());
  CHECK(q.rfind("[ example.midpoint.n2: the lienard-chipart encoding of the negation; FALSE is a proof ]\n", 0) == 0);
  CHECK(q.find("\nfinish\n") != std::string::npos);
  std::ifstream rerun(out + "/claims/example.midpoint.n2.lienard-chipart.qepcad.sh");
  const std::string sh((std::istreambuf_iterator<char>(rerun)), std::istreambuf_iterator<char>());
  CHECK(sh.find("qepcad +N20000000 < example.midpoint.n2.lienard-chipart.qepcad\n") != std::string::npos);
  // A reader reruns both without stabgeom, as the files say: z3 answers unsat, QEPCAD B FALSE.
  const auto z3 = run("/bin/sh", {"-c", "cd " + out + "/claims && z3 example.midpoint.n2.lienard-chipart.smt2"});
  CHECK(z3.out == "unsat\n");
  const auto qe = run("/bin/sh", {"-c", "cd " + out + "/claims && sh example.midpoint.n2.lienard-chipart.qepcad.sh"});
  CHECK(qe.out.find("An equivalent quantifier-free formula:\n\nFALSE\n") != std::string::npos);
  CHECK(std::filesystem::exists(out + "/report.json"));
  std::filesystem::remove_all(out);
  check_bad_input({"prove", dir + "/midpoint_n2.toml", "--backend", "cvc5"},
                  "--backend: no such back-end (read \"cvc5\"; expected z3, qepcad or all) [bad-usage]");
  check_bad_input({"prove", dir + "/midpoint_n2.toml", "--timeout", "0"},
                  "--timeout: out of range (read \"0\"; expected 0 < S <= 3600 seconds per encoding and part) [bad-usage]");
  // verify --prove takes the same --timeout, with the same guard.
  check_bad_input({"verify", "nik23.stodola", "--prove", "--timeout", "-1"},
                  "--timeout: out of range (read \"-1\"; expected 0 < S <= 3600 seconds per encoding and part) [bad-usage]");
  check_bad_input({"prove"}, "prove: give claim ids or files, or --all; not both and not neither (expected prove CLAIM|FILE... or prove --all) [bad-usage]");
  check_bad_input({"prove", "nik23.stodola", "--all"},
                  "prove: give claim ids or files, or --all; not both and not neither (expected prove CLAIM|FILE... or prove --all) [bad-usage]");
}

namespace {
// Calls back with (solver input stem, part) for every part of the committed proofs report
// (reports/generated/proofs, tools/prove_catalogue.sh) that a back-end whose name starts with
// `backend` proved; returns how many there were. A part proved through a [symmetry] from
// another part's proof (by_symmetry) is called back with that part, which must be a part of
// the same claim proved itself.
template <class Part>
int for_each_proved_part(const std::string& backend, Part each) {
  std::ifstream report_file(std::string(STABGEOM_PROOFS) + "/report.json");
  REQUIRE(report_file);
  const auto report = nlohmann::json::parse(report_file);
  int proofs = 0;
  for (const auto& claim : report["claims"]) {
    const std::string id = claim["id"];
    const auto parts = claim.contains("parts") ? claim["parts"] : nlohmann::json::array({claim});
    for (const auto& part : parts) {
      if (part.value("strength", "") != "proved" || part.value("backend", "").rfind(backend, 0) != 0) continue;
      const nlohmann::json* proof = &part;
      if (part.contains("by_symmetry")) {
        INFO(id << " (" << part.value("label", "") << ") by the symmetry from " << part["by_symmetry"]);
        const auto source = std::find_if(parts.begin(), parts.end(), [&](const nlohmann::json& p) {
          return p.value("label", "") == part["by_symmetry"].get<std::string>();
        });
        REQUIRE(source != parts.end());
        CHECK(source->value("strength", "") == "proved");
        CHECK_FALSE(source->contains("by_symmetry"));
        proof = &*source;
      }
      each(stabgeom::run::prove_units::solver_input_stem(id, proof->value("label", "")), *proof);
      ++proofs;
    }
  }
  return proofs;
}
}  // namespace

TEST_CASE("every proof of the committed proofs report reruns in plain z3", "[cli][prove]") {
  // Each part proved there has its solver inputs beside it, and z3 alone answers unsat on
  // one of them; QEPCAD B's inputs are checked to be the same negation's (the first line
  // names the part).
  const std::string dir = STABGEOM_PROOFS;
  const int proofs = for_each_proved_part("z3 ", [&](const std::string& stem, const nlohmann::json& part) {
    INFO(stem);
    // The encoding that proved it first (parts name it), then the other; the first unsat
    // is the rerun proof (the other encoding may time out: that is why there are two).
    std::vector<std::string> order{part.value("encoding", std::string("lienard-chipart"))};
    order.push_back(order[0] == "routh" ? "lienard-chipart" : "routh");
    bool unsat = false;
    for (const auto& encoding : order) {
      const std::string file = stem + "." + encoding + ".smt2";
      if (unsat || !std::filesystem::exists(dir + "/claims/" + file)) continue;
      const auto r = run("/bin/sh", {"-c", "cd '" + dir + "/claims' && z3 -T:20 '" + file + "'"});
      unsat = r.out == "unsat\n";
    }
    CHECK(unsat);
  });
  CHECK(proofs >= 20);
}

TEST_CASE("every part of the committed proofs report proved by a certificate is proved by it again", "[cli][prove]") {
  // A certificate asks no solver, so `verify ID --no-prove` (which runs none) redoes it: the
  // same parts read proved, by the same back-end, with the same certificate.
  std::ifstream report_file(std::string(STABGEOM_PROOFS) + "/report.json");
  REQUIRE(report_file);
  const auto report = nlohmann::json::parse(report_file);
  std::map<std::string, int> certified;  // back-end -> parts
  const std::map<std::string, std::string> field{{"positivity certificate", "positivity"}, {"Hermite certificate", "hermite"}};
  for (const auto& claim : report["claims"]) {
    const auto parts = claim.contains("parts") ? claim["parts"] : nlohmann::json::array({claim});
    std::map<std::string, std::pair<std::string, std::string>> expected;  // label -> back-end, certificate
    for (const auto& part : parts)
      if (const auto f = field.find(part.value("backend", "")); f != field.end())
        expected[part.value("label", "")] = {f->first, part.value(f->second, "")};
    if (expected.empty()) continue;
    const std::string id = claim["id"];
    INFO(id);
    const auto r = stabgeom_cli({"verify", id, "--no-prove", "--budget", "20", "--json"});
    REQUIRE(r.exit_code == 0);
    const auto again = nlohmann::json::parse(r.out)["claims"][0];
    const auto now = again.contains("parts") ? again["parts"] : nlohmann::json::array({again});
    for (const auto& part : now) {
      const auto it = expected.find(part.value("label", ""));
      if (it == expected.end()) continue;
      const auto& [backend, text] = it->second;
      CHECK(part.value("strength", "") == "proved");
      CHECK(part.value("backend", "") == backend);
      CHECK(part.value(field.at(backend), "") == text);
      CHECK_FALSE(text.empty());
      ++certified[backend];
      expected.erase(it);
    }
    CHECK(expected.empty());
  }
  CHECK(certified["positivity certificate"] >= 6);  // nik23.kuznetsov-nikolaev at n = 5 ... 10 (n = 3, 4: z3 first)
  // nik23.hb-phase.monotone.fixed-degree at n = 7, 8; nik23.thm3_3.hb.necessary.fixed-degree at
  // n = 6, 7; nik23.thm3_3.phase.fixed-degree and nik23.hb-phase.range.corrected.fixed-degree at n = 6 ... 8.
  CHECK(certified["Hermite certificate"] >= 10);
}

TEST_CASE("every proof with a universally quantified region reruns in plain qepcad", "[cli][prove][qepcad]") {
  // The parts of reports/generated/proofs whose negation needs every point of a plane
  // unstable (Z3 decides them with NL-QSAT, which the plain-z3 test reruns): the .qepcad.sh
  // beside them, the second back-end, answers FALSE, the proof.
  const std::string dir = STABGEOM_PROOFS;
  int universal = 0;
  for_each_proved_part("", [&](const std::string& stem, const nlohmann::json&) {
    const std::string file = stem + ".lienard-chipart.qepcad.sh";
    std::ifstream in(dir + "/claims/" + stem + ".lienard-chipart.qepcad");
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (text.find("(A k") == std::string::npos) return;
    INFO(file);
    ++universal;
    const auto r = run("/bin/sh", {"-c", "cd '" + dir + "/claims' && sh '" + file + "'"});
    const auto at = r.out.find("An equivalent quantifier-free formula:");
    REQUIRE(at != std::string::npos);
    CHECK(r.out.find("FALSE", at) != std::string::npos);
    CHECK(r.out.find("TRUE", at) == std::string::npos);
  });
  CHECK(universal >= 2);  // nik23.example2.sufficient.fixed-degree and the "<=" of nik22.n5.a2a1...
}

TEST_CASE("the every-n lemmas have teeth: each mutant is refuted at a point that check reproduces", "[cli][prove]") {
  // Copies of the catalogue's phase-rate claims with one step weakened or wrong: z3 must
  // refute exactly that conjunct (or the one conclusion), and the re-check command it prints
  // must find it violated. The copies of the segment and chain-rule steps keep their
  // uses = ["nik23.hb-phase.rate.every-n"], which a user's file may cite.
  const std::string catalogue = std::string(STABGEOM_SOURCE_DIR) + "/proofs/catalogue/";
  const stabgeom::test::Scratch s("cli_every_n_mutants");
  struct Mutant {
    std::string source, from, to, name, conjunct;  // conjunct "": a claim of one part
  };
  const std::vector<Mutant> mutants{
      // the linear factor has equality, so the strict inequality fails
      {"nik23_hb_phase_rate_every_n.toml", "om*mL(om) >= uL(om)*vL(om)", "om*mL(om) > uL(om)*vL(om)", "linear", "conjunct 1"},
      // the sine inequality needs Q's inequality strict
      {"nik23_hb_phase_rate_every_n.toml", "(X > qu*qv and X > -(qu*qv) and", "(X >= qu*qv and X >= -(qu*qv) and", "sine", "conjunct 5"},
      // the segment step needs both inequalities strict
      {"nik23_thm3_1_every_n.toml", "not (om*mc > cu*cv and om*mc > -(cu*cv) and om*me > eu*ev",
       "not (om*mc >= cu*cv and om*mc >= -(cu*cv) and om*me >= eu*ev", "segment", ""},
      // the chain rule without its factor 2
      {"nik23_hb_phase_monotone_every_n.toml", "dhu = \"2*om*dU0\"", "dhu = \"om*dU0\"", "chain", ""},
  };
  std::vector<std::string> args{"prove"};
  for (const auto& m : mutants) {
    std::string text = stabgeom::test::slurp(catalogue + m.source);
    const auto at = text.find(m.from);
    REQUIRE(at != std::string::npos);
    text.replace(at, m.from.size(), m.to);
    const auto id = text.find("id = \"nik23.");
    REQUIRE(id != std::string::npos);
    text.replace(id, 12, "id = \"mutant." + m.name + ".");  // a user's file may not take a built-in id
    stabgeom::test::spit(s / (m.name + ".toml"), text);
    args.push_back(s / (m.name + ".toml"));
  }
  for (const std::string a : {"--backend", "z3", "--timeout", "10", "--json"}) args.push_back(a);
  const auto r = stabgeom_cli(args);
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  REQUIRE(j["claims"].size() == mutants.size());
  auto reproduces = [](const std::string& recheck) {
    std::vector<std::string> words = stabgeom_args(recheck);
    REQUIRE(words.size() > 1);
    words.push_back("--json");
    const auto check = stabgeom_cli(words);
    CHECK(check.exit_code == 0);
    const auto at = nlohmann::json::parse(check.out);
    CHECK(at["hypothesis"] == "true");
    CHECK(at["violated"] == true);
  };
  for (std::size_t i = 0; i < mutants.size(); ++i) {
    const auto& claim = j["claims"][i];
    INFO(mutants[i].name);
    CHECK(claim["verdict"] == "refuted");
    if (mutants[i].conjunct.empty()) {
      REQUIRE(claim.contains("certificate"));
      reproduces(claim["certificate"]["recheck"].get<std::string>());
      REQUIRE(claim["uses"].size() == 1);  // cited; this run does not judge it, the built-in store proves it
      CHECK(claim["uses"][0] == nlohmann::json{{"claim", "nik23.hb-phase.rate.every-n"}, {"proved", true}, {"by", "reports/generated/proofs"}});
      continue;
    }
    for (const auto& part : claim["parts"]) {
      INFO(part["label"]);
      if (part["label"] != mutants[i].conjunct) {
        CHECK(part["strength"] == "proved");  // the other lemmas still hold
        continue;
      }
      REQUIRE(part["verdict"] == "refuted");
      reproduces(part["recheck"].get<std::string>());
    }
  }
}
