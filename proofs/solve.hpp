// Decision procedures over the claim language: a part of a claim (claim_file.hpp) is
// proved when its negation, "some point of the box satisfies every hypothesis and
// violates the conclusion", is unsatisfiable.
//
// The negation is encoded exactly, with the exact evaluator's three-valued semantics:
// every formula becomes a pair (definitely true, definitely false) and every term carries
// the condition under which it is defined (no zero divisor, a polynomial that does not
// vanish identically), so a point where the exact evaluation is undecided is no
// counterexample here either. Root predicates become conditions on the coefficients:
//  - stable(P): over each possible degree d of P at the point (the coefficients above d
//    zero, the d-th not), Hurwitz stability of degree d, in one of two encodings:
//      "lienard-chipart": every coefficient of the sign of the leading one, and the
//        Hurwitz determinants Delta(d-1), Delta(d-3), ... of that sign too;
//      "routh": the regular Routh table with one auxiliary variable per entry, its first
//        column positive (instability: a first non-positive entry);
//  - shifted_stable(P, sigma): stable(P(s - sigma));
//  - sector_stable(P, mu): stable(|P(w (mu - j))|^2) (geom::sector_polynomial);
//  - schur_stable(P): the Moebius image (w - 1)^d P((w + 1)/(w - 1)) Hurwitz of degree d.
//  - real_simple_roots(P), at each degree d >= 2: true is "P = a_d (s - r_1) ... (s - r_d)
//    with r_1 < ... < r_d", false is "P(u + jv) = 0 with v > 0, or P(w) = P'(w) = 0"; the
//    roots r, u, v and w are fresh existential variables in both polarities, so the
//    negation stays existential (QEPCAD B quantifies them with E).
//  - interlaced(P, Q): with the sorted root variables r of P and t of Q, true is
//    Q(r_i) != 0, Q(r_i) Q(r_i+1) < 0 and P(t_j) P(t_j+1) < 0; false is either not
//    real_simple_roots, or one of those failing.
//  - region_empty(P) (Hurwitz, on a plane or section of fixed degree): "non-empty" is
//    stable(P) at existential plane coordinates, "empty" unstable at universal ones; each
//    occurs with its own polarity, so the negation is prenex (E params)(E k)(A k). Z3
//    takes the parts without universal coordinates, QEPCAD B all.
// The other region and curve predicates and the root counts have no encoding yet: such a
// part is "unsupported" and keeps its sampling verdict.
//
// Z3 (its C++ API, the nlsat decision procedure for nonlinear real arithmetic) decides the
// encodings. What decides is the SMT-LIB file written for the reader, run as the plain
// `z3 FILE` runs it (Z3_eval_smtlib2_string in a context of its own): nlsat's course
// depends on how its input came to be, and neither a proof of the encoder's own terms nor
// one of the parsed file given to a solver object need rerun from the file. A model (a
// counterexample) is then taken from the encoder's terms, rationalised, and trusted only
// after the exact evaluator finds the point violated.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "proofs/claim_file.hpp"

namespace stabgeom::proofs::solve {

enum class Encoding { lienard_chipart, routh };
// "lienard-chipart", "routh"; the inverse is nullopt for a name that is none.
std::string_view to_string(Encoding e);
std::optional<Encoding> encoding_named(std::string_view name);

enum class Answer {
  unsat,        // no counterexample exists: the part is proved
  sat,          // a model was found and the exact evaluator confirms it: a counterexample
  bad_model,    // a model was found but failed the exact check: reported, never trusted
  exists,       // QEPCAD B: a counterexample exists (it gives no point; never a certificate)
  unknown,      // the solver gave up (or its time ran out)
  unsupported,  // the part uses something without an encoding
};
// "unsat", "sat", "bad-model", "exists", "unknown", "unsupported"; and the inverse.
std::string_view to_string(Answer a);
std::optional<Answer> answer_named(std::string_view name);

struct Attempt {
  Answer answer = Answer::unknown;
  Encoding encoding = Encoding::lienard_chipart;
  double seconds = 0;
  std::string note;                 // why unknown or unsupported, what the bad model was
  std::optional<Point> model;       // for sat: the rationalised counterexample
  std::string smt2;                 // the solver's input (SMT-LIB 2), for a reader to rerun: what was decided
  std::string qepcad;               // or QEPCAD B's input
  long qepcad_cells = 0;            // and the memory (+N cells) QEPCAD B was last run with
  // z3 under a resource limit (its rlimit, deterministic): what the answer cost, in the
  // same units. 0 where no limit was set.
  long effort = 0;
  bool cut = false;                 // the wall-clock cap (--timeout) ended it, not the effort
};

// "z3 4.8.12"
std::string z3_version();

// The SMT-LIB input that prove_part decides for this part and encoding, exactly as it writes
// it (what `z3 FILE` reruns, and what the proof store's digests are of); empty, with `why`
// set, where the part has no encoding.
std::string smt2_input(const FileClaim::Part& part, Encoding encoding, std::string& why);

// Decides one part with one encoding, within `timeout` seconds and, where `rlimit` > 0,
// within z3's deterministic resource limit: the file then starts with
// (set-option :rlimit N), so that `z3 FILE` reruns it with the same bound.
Attempt prove_part(const FileClaim::Part& part, Encoding encoding, double timeout, long rlimit = 0);

// The solver input of a file: its text without the option lines that a run put first (the
// resource limit), which is what the proof store's digests are of.
std::string without_options(const std::string& smt2);

// Whether the point, substituted, satisfies the encoding's negation (Z3 on a ground
// formula): the independent check of a refutation found by other means.
bool ground_violation(const FileClaim::Part& part, const Point& p, Encoding encoding);

// ---- QEPCAD B (solve_qepcad.cpp) ----
// The Lienard-Chipart negation as QEPCAD B's input: every free parameter existentially
// quantified, the box and the negation as one prenex formula over integer polynomials.
// Empty, with `why` set, where it cannot be written (integer parameters, conditional terms),
// or not within `seconds` (then *too_large is set: the expansion is exponential in n).
std::string qepcad_input(const FileClaim::Part& part, std::string& why, double seconds = 60, bool* too_large = nullptr);

// "qepcad B 1.74", read off the program's banner; empty when qepcad is not installed.
std::string qepcad_version();

// The command that reruns an input file without stabgeom: "qepcad +N20000000 < FILE"
// (`cells`: the +N a run used; 0: the first run's).
std::string qepcad_command(const std::string& file, long cells = 0);

// Decides one part with QEPCAD B (a subprocess, killed after `timeout` seconds): FALSE is a
// proof (unsat), TRUE says a counterexample exists (exists), anything else is unknown.
Attempt qepcad_part(const FileClaim::Part& part, double timeout);

}  // namespace stabgeom::proofs::solve
