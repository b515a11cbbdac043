// The stabgeom subcommands. Each registers its options on the CLI11 app (the one options
// table of that command) and returns the action to run once parsing succeeded.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <iosfwd>

namespace stabgeom::cli {

// Largest polynomial degree any command accepts (documented in README.md).
inline constexpr int kMaxInputDegree = 200;

using Action = std::function<int(std::ostream& out)>;

// --seed S: a whole number 0 <= S < 2^64, written in decimal digits. CLI11 alone would wrap
// "-1" and collapse values past 2^64 into one seed.
inline CLI::Validator seed_validator() {
  return CLI::Validator(
      [](std::string& s) -> std::string {
        const bool digits = !s.empty() && s.size() <= 20 && s.find_first_not_of("0123456789") == std::string::npos;
        // 2^64 - 1 = 18446744073709551615 has 20 digits: compare as text at that length.
        if (!digits || (s.size() == 20 && s > "18446744073709551615"))
          return "out of range (read \"" + s + "\"; expected a whole number 0 <= S < 2^64)";
        return {};
      },
      "0 <= S < 2^64");
}

void add_hurwitz_command(CLI::App& app, Action& action);
void add_region_command(CLI::App& app, Action& action);
void add_curve_command(CLI::App& app, Action& action);
void add_claims_commands(CLI::App& app, Action& action);

}  // namespace stabgeom::cli
