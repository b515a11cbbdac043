// The command lines that re-check a result, in one place that the CLI owns: proofs/ and
// reports/ print them beside every witness, certificate and report entry, so their syntax
// is the CLI's and must change with it (tests/cli runs each form through the CLI).
// A small library of its own (stabgeom_command_lines) that the lower layers link.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>

#include "geom/rational.hpp"

namespace stabgeom::cli::command_lines {

// "stabgeom hurwitz -- a0 a1 ... an" (ascending).
std::string hurwitz(std::span<const Q> ascending);
// The same with --gamma SPEC first, unless spec is "hurwitz".
std::string hurwitz(std::span<const Q> ascending, std::string_view gamma_spec);
// "stabgeom region|curve --plane ai,aj --coeffs c0,...,_,..." (the plane's entries as _).
std::string plane(std::string_view command, std::span<const Q> ascending, int i, int j);
// "stabgeom region|curve --section \"p0;p1;p2\"" (each a comma list, ascending; "0" if empty).
std::string section(std::string_view command, std::span<const Q> p0, std::span<const Q> p1, std::span<const Q> p2);
// "stabgeom curve --parametric \"x;y\" --range LO,HI" (x, y comma lists, ascending).
std::string parametric_curve(std::span<const Q> x, std::span<const Q> y, std::string_view range);
// "stabgeom check TARGET [--params P]": a claim id or a claim file, at a point (quoted when
// it holds a shell pattern character such as the brackets of a[0]=...).
std::string check(std::string_view target, std::string_view params);
// "stabgeom verify ID --seed S --budget N [--method M]", or "--claims FILE" for a file.
std::string verify(std::string_view id, std::string_view file, std::uint64_t seed, long budget, std::string_view method);

// The file stem of a part's solver inputs in a report's claims/ (what "z3 FILE" names):
// "ID" or "ID.LABEL" with the label made a file-name piece, distinct per part:
// ("nik23.stodola", "n = 5, =>") -> "nik23.stodola.n5.forward".
std::string solver_input_stem(std::string_view id, std::string_view label);

}  // namespace stabgeom::cli::command_lines
