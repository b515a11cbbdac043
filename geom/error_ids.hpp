// Every error id stabgeom throws (Error::id, the "[id]" at the end of each message), with
// what it means: the one table. Scripts match these ids, so they are a public contract; the
// README lists them, Error's constructor refuses an id that is not here (an InternalError),
// and tests/geom/error_ids_test.cpp checks the sources and the README against this table.
#pragma once

#include <string_view>

namespace stabgeom {

struct ErrorId {
  std::string_view id, meaning;
};

inline constexpr ErrorId kErrorIds[] = {
    {"bad-number", "a number that is not an exact rational (decimal, fraction, exponent)"},
    {"zero-denominator", "a fraction with denominator zero"},
    {"number-too-large", "a number beyond the limits (digits, exponent, bits)"},
    {"no-coefficients", "a polynomial given without coefficients"},
    {"zero-polynomial", "a polynomial that is identically zero"},
    {"degree-too-large", "a polynomial of degree beyond the limit (200)"},
    {"bad-usage", "options or arguments that do not fit together, out of range or unknown"},
    {"bad-plane", "a --plane that does not name two distinct coefficients of the polynomial"},
    {"bad-gamma", "a root region Γ (--gamma, or hurwitz/shift/sector/disc in a claim) that is malformed or out of range"},
    {"bad-section", "a --coeffs section that is malformed or does not fit the plane"},
    {"degenerate-section", "a section whose D-decomposition is degenerate (no curve can be drawn)"},
    {"cannot-write", "an output (--out, --svg, --checkpoint) that cannot or may not be written"},
    {"no-curve", "a D-curve requested where the section has none"},
    {"bad-curve", "a malformed curve request"},
    {"bad-range", "a parameter range that is empty, reversed or malformed"},
    {"degenerate-curve", "a D-curve that degenerates (vanishes identically)"},
    {"unknown-claim", "a claim id that is not in the catalogue"},
    {"bad-params", "--params that do not name the claim's parameters or lie outside their ranges"},
    {"bad-checkpoint", "a checkpoint that is not one, was written with other options, or was edited"},
    {"bad-claim-file", "a claim file that cannot be read or is malformed (file:line:column named)"},
    {"bad-store", "a --store directory that holds no proof store (a stale or broken entry is reported, not an error)"},
    {"division-by-zero", "an exact expression that divides by zero"},
    {"degenerate-polynomial", "a polynomial whose leading coefficient vanishes where a degree is needed"},
    {"bad-altitude", "an altitude outside the aerodynamic model's range"},
    {"rank-failed", "under mpirun, a rank other than 0 could not set up the run (it prints why)"},
    {"time-limit", "the time limit (--seconds) was reached before an answer: undecided, exit code 3"},
};

inline bool is_error_id(std::string_view id) {
  for (const auto& e : kErrorIds)
    if (e.id == id) return true;
  return false;
}

}  // namespace stabgeom
