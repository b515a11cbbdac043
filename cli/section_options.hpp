// The options that name a section, shared by the commands that take one:
//   --plane ai,aj --coeffs c0,...,cn   or   --section "p0;p1;p2"
#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <string>

#include "geom/curve.hpp"
#include "geom/section.hpp"
#include "geom/stop.hpp"

namespace stabgeom::cli {

struct SectionOptions {
  std::string plane, coeffs, section;
  std::string gamma = "hurwitz";  // --gamma hurwitz|shift:SIGMA|sector:MU|disc:C,R
  double seconds = 0;             // --seconds: a time limit (0: none)
};

void add_section_options(CLI::App& sub, SectionOptions& o);

// The time limit of --seconds for the command's exact work, from now: past it the exact
// loops stop (geom/stop.hpp) and the command ends undecided, exit 3 [time-limit]. Error
// (bad-usage) for a negative or absurd value.
std::optional<StopDeadline> time_limit(const SectionOptions& o);

// The section the options name, along --gamma; Error (exit 2) on bad input, naming the option.
geom::Section section_from(const SectionOptions& o, const std::string& command);

// A plane parametric curve from --parametric "X;Y[;D]" (ascending coefficients in t;
// the point is (X, Y) / D, D = 1 when absent) and --range lo,hi (hi may be inf). Error
// (exit 2) on bad input, naming the option.
geom::ParametricCurve parametric_from(const std::string& spec, const std::string& range);

}  // namespace stabgeom::cli
