// Verdicts: a claim judged over its parameter space.
//
// The random method (this file) draws seeded points of the parameter space — log-uniform
// in positive ranges, rounded to the simplest rational within 2^-12 relative so that
// certificates stay short — and evaluates each exactly. The first point whose exact
// evaluation violates the claim refutes it. Same claim, seed and budget: same verdict,
// byte for byte (the generator is splitmix64, the rounding exact).
#pragma once

#include <atomic>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "proofs/claim.hpp"
#include "proofs/method.hpp"

namespace stabgeom::proofs {

struct Certificate {
  Point point;
  Evaluation evaluation;
  std::string recheck;  // the command that re-checks it without searching
};

// What a verdict says, and for a confirmation how strong it is: closed types, so that no
// string comparison decides a verdict. Their names (to_string) are the JSON and text ones.
enum class Outcome { confirmed, refuted, inconclusive };
enum class Strength {
  none,               // for refuted and inconclusive
  proved,             // a decision procedure's answer, or an exact finite computation
  argued,             // an argument in words (the claim's `proof`), checked at the sampled points
  exact_instances,    // every sampled instance decided exactly
  no_counterexample,  // some sampled instances undecided
};
std::string_view to_string(Outcome o);
std::string_view to_string(Strength s);
// The inverse of to_string; nullopt for a name that is none.
std::optional<Outcome> outcome_named(std::string_view name);
std::optional<Strength> strength_named(std::string_view name);
// Both names with the strength in parentheses: "confirmed (proved)", "refuted".
std::string verdict_label(Outcome o, Strength s);
// Lower is worse: refuted, inconclusive, then confirmed from the weakest strength up
// (no-counterexample, exact-instances, argued, proved).
int badness(Outcome o, Strength s);

// A proof taken from the proof store (proof_store.hpp): where its solver input is, the
// input's digest, and the command that reruns the proof without stabgeom.
struct StoredRef {
  std::string file, digest, rerun;
  friend bool operator==(const StoredRef&, const StoredRef&) = default;
};

// A claim that this one's argument rests on (FileClaim::uses), and whether every part of it
// is proved: by this run's verdict of it, or by the proof store the run reads.
struct Use {
  std::string claim;
  bool proved = false;
  std::string by;  // "this run", or the store as shown ("reports/generated/proofs"); "" where neither judged it
  friend bool operator==(const Use&, const Use&) = default;
};
// What a verdict says of it: "every part proved: by this run", "not every part proved by the
// proof store DIR", or "not judged by this run, which reads no proof store".
std::string use_status(const Use& u);

// One part of a claim judged in parts (a claim file's degree-family instance, or one
// direction of an "iff"; claim_file.hpp).
struct PartVerdict {
  std::string label;      // "n = 5, =>"
  std::string direction;  // "", "=>" or "<="
  std::vector<std::pair<std::string, long>> families;  // the instance's family parameters
  Outcome verdict = Outcome::inconclusive;
  Strength strength = Strength::none;
  std::string reason;
  std::string recheck;    // the certificate's re-check command, for a refuted part
  long instances = 0;     // points where the hypothesis held and the conclusion was decided
  std::string backend;    // for a part decided by a decision procedure: "z3 4.8.12"
  std::string encoding;   // and its encoding: "lienard-chipart" or "routh"
  double seconds = 0;     // the decision procedure's time on it
  long effort = 0;        // or, under a resource limit, its work (z3's rlimit count)
  std::vector<std::string> agreed;  // its independent re-checks that agreed (Verdict::agreed)
  std::optional<StoredRef> stored;  // a proof from the proof store
  std::string normalised;           // Verdict::normalised
  std::string by_symmetry;          // Verdict::by_symmetry
  std::string positivity;           // Verdict::positivity
  std::string hermite;              // Verdict::hermite
};

// Per degree n, the strongest evidence there is (Verdict::degrees): a proof (which back-end,
// and through which fixed-degree form), exact instances (how many points decided), an
// argument in words, a refutation, or nothing.
struct DegreeVerdict {
  long n = 0;
  Outcome verdict = Outcome::inconclusive;
  Strength strength = Strength::none;
  std::string backend;
  double seconds = 0;
  std::string via;      // the data claim that states this one at n (Claim::forms), or "" (itself)
  long instances = 0;   // points where the hypothesis held and the conclusion was decided
  std::string recheck;  // a refutation's re-check command (a form's, where `via` is set)
};

struct Verdict {
  std::string id;
  // refuted (with certificate), confirmed (with strength), inconclusive (reason).
  Outcome verdict = Outcome::inconclusive;
  // For confirmed: proved, argued, exact-instances (every instance decided exactly) or
  // no-counterexample (some instances undecided).
  Strength strength = Strength::none;
  std::string reason;
  std::optional<Certificate> certificate;  // shrunk (certify.hpp)
  std::optional<Certificate> found;        // as first found, before shrinking
  // For a verdict without certificate: the first point drawn where the hypothesis held and
  // the conclusion was decided (or else the first point drawn), for reports to show.
  std::optional<Point> representative;
  // For a search: the point of largest margin it found (the worst case: the largest
  // violation, or the closest approach to one), rationalised and evaluated exactly.
  std::optional<Certificate> worst_case;
  double worst_margin = 0;
  long budget = 0;       // points drawn at most
  long instances = 0;    // points drawn
  long hypothesis_held = 0;
  long decided = 0;      // of those, conclusion decided exactly
  std::uint64_t seed = 0;
  Method method = Method::random;
  // A claim without a floating margin, sampled where the search would have searched (its
  // JSON method reads "random (no margin)").
  bool no_margin = false;
  long evaluations = 0;     // margin evaluations of the search
  // For a certificate found by the search: the margin evaluations, counted run by run in
  // run order, up to the one that proposed it (-1: none). Independent of the thread count.
  long evaluations_to_certificate = -1;
  bool interrupted = false;
  // Set when the verdict was read from a checkpoint (--checkpoint FILE) and not judged by
  // this run: the file's name (shown in the text, JSON, HTML and Markdown).
  std::string resumed_from;
  // For a proof of a scale-normalised form ([scaling], scaling.hpp): the form and the domain
  // the proof covers ("s -> lambda s: ...; a[n - 1] = 1; every a[0] > 0, ... with a[4] = 1").
  std::string normalised;
  // For a conjunct proved through a declared [symmetry] (symmetry.hpp) from another one's
  // proof: the label of the part whose proof it is ("n = 7, k = 4").
  std::string by_symmetry;
  // For a part whose conclusion has a positivity certificate (positivity.hpp), which proves
  // it without a solver: what the certificate shows. Empty: none.
  std::string positivity;
  // For a part whose conclusion has no positivity certificate but a Hermite certificate
  // (hermite.hpp), which proves it without a solver: what the certificate shows. Empty: none.
  std::string hermite;
  // For a claim with uses = [...]: each used claim and what this run knows of its proof
  // (forms.hpp: with_uses). The claim's own verdict is its parts'; these are its lemmas.
  std::vector<Use> uses;
  std::vector<PartVerdict> parts;  // for a claim judged in parts; empty otherwise
  // For a verdict of a decision procedure (prove.hpp): which one, its encoding, its time,
  // and what the independent re-check (the other encoding) said.
  std::string backend, encoding, confirmation;
  double seconds = 0;
  long effort = 0;  // under a resource limit (--prove-effort): the work, z3's rlimit count; seconds is then 0
  // The independent re-checks that agreed, each "back-end (encoding)": "z3 4.8.12 (routh)",
  // "qepcad B 1.74 (lienard-chipart)". Empty where none did.
  std::vector<std::string> agreed;
  std::optional<StoredRef> stored;  // a proof from the proof store
  // Per degree, for a claim that has degrees (a degree family's parts, an integer parameter
  // n, or fixed-degree forms): set where the evidence is more than the parts', else empty
  // (degrees_of computes it from the parts).
  std::vector<DegreeVerdict> degrees;
};

// The method as the JSON's "method" field names it: "search", "prove", "random", or
// "random (no margin)".
std::string method_label(const Verdict& v);

// Per degree: v.degrees where set; else, for a claim judged in parts with one family
// parameter (a degree family), the worst verdict of each degree's parts (refuted, then
// inconclusive, then confirmed by its weakest strength), with the back-end of a proof.
// Empty for any other claim.
std::vector<DegreeVerdict> degrees_of(const Verdict& v);

// The degrees in runs of one verdict: "proved for n = 3 … 7 (z3 4.8.12); exact-instances
// for n = 8 … 14; refuted for n = 15", a proof through a form naming it ("(z3 4.8.12 via
// nik23.thm3_1.fixed-degree)"). Empty where degrees_of is.
std::string degree_summary(const Verdict& v);

// Certificate for p: the evaluation and the re-check command.
Certificate certificate_at(const Claim& claim, const Point& p);

struct VerifyOptions {
  std::uint64_t seed = 1;
  long budget = 200;
  // Set (by SIGINT / SIGTERM): stop drawing; the verdict is inconclusive and interrupted.
  const std::atomic<bool>* interrupt = nullptr;
};

Verdict verify_random(const Claim& claim, const VerifyOptions& options);

// The same in pieces, for sharing one claim's points out (cli/cluster.hpp): a piece
// evaluates the points [begin, end) of the sequence verify_random draws (the generator
// jumps past the points before `begin` at no cost), and baseline_verdict joins the
// pieces, in order, into verify_random's verdict.
struct BaselinePiece {
  long begin = 0;  // the index of its first point
  long instances = 0, hypothesis_held = 0, decided = 0, hypothesis_undecided = 0;
  std::optional<Point> first_drawn, first_decided;
  std::string undecided_reason;  // the first
  std::optional<Point> violated;  // the first point that refutes: the piece stops there
  bool interrupted = false;
  // For a claim with a degree parameter (degree_parameter): per degree drawn, the points
  // where the hypothesis held and those of them decided, in increasing n.
  struct DegreeCount {
    long n = 0, held = 0, decided = 0;
  };
  std::vector<DegreeCount> by_degree;
};
// The index of a claim's degree parameter: an integer parameter named n with lo < hi; or
// nullopt. (A claim file's degrees are its families, each judged as its own part.)
std::optional<std::size_t> degree_parameter(const Claim& claim);
// How many points the pieces of a baseline of `budget` points take each (the last fewer).
inline constexpr long kBaselinePiece = 250;
// The number of points verify_random evaluates: 1 for a space of one point, else budget.
long baseline_points(const Claim& claim, long budget);
BaselinePiece baseline_piece(const Claim& claim, const VerifyOptions& options, long begin, long end);
Verdict baseline_verdict(const Claim& claim, const VerifyOptions& options, const std::vector<BaselinePiece>& pieces);
// What baseline_verdict will say of the pieces, without its certificate: nullopt when it
// says "interrupted" (a piece cut short before any refuted), else whether it refutes.
std::optional<bool> baseline_refutes(const std::vector<BaselinePiece>& pieces);

// A refutation at a degree: the certificate's degree entry of v.degrees becomes refuted
// (with its re-check), for a claim with a degree parameter.
void refute_degree(const Claim& claim, Verdict& v);

// The command that evaluates a claim at a point: "stabgeom check ID --params ...".
std::string check_command(const Claim& claim, const Point& p);

}  // namespace stabgeom::proofs
