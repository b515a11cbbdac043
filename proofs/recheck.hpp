// The command lines that re-check or rerun a result, in one place: witnesses, certificates
// and report entries print them, so their syntax is the CLI's and must change with it
// (tests/cli runs every form, for every Method, through the CLI).
//
// Every argument that comes from outside (a claim file's path, a claim id, a point) is
// quoted for a POSIX shell where it needs it (shell_word), so that pasting a printed line
// runs exactly the command it names and nothing else.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>

#include "geom/rational.hpp"
#include "proofs/method.hpp"

namespace stabgeom::proofs::recheck {

// `word` as one word of a POSIX shell command: unchanged when it holds only characters
// that no shell treats specially (letters, digits and _ - . / , = : + @ %), otherwise in
// single quotes, each ' inside written as '\''. The empty word is ''.
std::string shell_word(std::string_view word);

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
// "stabgeom check TARGET [--params P]": a claim id or a claim file, at a point.
std::string check(std::string_view target, std::string_view params);

// What reruns a verdict: the method that made it and that method's options.
struct Rerun {
  Method method = Method::search;
  std::uint64_t seed = 1;
  long budget = 200;
  bool prove = false;                 // verify --prove
  double timeout = 20;                // prove, verify --prove: seconds per encoding and part
  std::string_view backend = "all";   // prove: z3, qepcad or all
  bool no_prove = false;              // verify --no-prove
  long effort = 0;                    // --prove-effort N; 0: the default (none for prove)
};
// random and search: "stabgeom verify ID --seed S --budget N [--method random] [--prove
// --timeout T | --no-prove] [--prove-effort E]", or "--claims FILE" for a claim file;
// prove: "stabgeom prove ID|FILE --timeout T --seed S --budget N [--backend B]
// [--prove-effort E]" (a prove run's verdict is prove's).
std::string rerun(std::string_view id, std::string_view file, const Rerun& how);

}  // namespace stabgeom::proofs::recheck
