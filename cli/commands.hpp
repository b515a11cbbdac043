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

void add_hurwitz_command(CLI::App& app, Action& action);
void add_region_command(CLI::App& app, Action& action);
void add_curve_command(CLI::App& app, Action& action);
void add_claims_commands(CLI::App& app, Action& action);

}  // namespace stabgeom::cli
