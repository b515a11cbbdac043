// Claim files: users state their own claims in TOML, without recompiling.
//
// A file declares the parameters with exact ranges, named polynomials in s, named
// subexpressions, optionally the plane or section that region predicates look at, the
// hypotheses and the conclusion (formulas of the claim language, formula.hpp), and the
// expected verdict. Example (examples/ has more; README.md documents every key):
//
//   id = "example.gauss-lucas"
//   statement = "the derivative of a stable polynomial is stable, n = 3 ... 8"
//   expect = "confirmed"
//   [parameters]
//   n = { range = [3, 8], integer = true }        # a degree family: judged per n
//   a = { range = ["1/16", 16], indices = [0, "n - 1"] }   # a[0] ... a[n-1]
//   [polynomials]
//   P = "s^n + sum(a[k]*s^k, k, 0, n - 1)"
//   [claim]
//   hypotheses = ["stable(P)"]                     # a list: all of them
//   conclusion = "stable(diff(P))"                 # any formula
//
// The older form stays valid: `[polynomial] coefficients = [...]` (ascending) names its
// polynomial P, and a term list as conclusion is their conjunction. Every term is decided
// exactly at rational points. Limits (enforced, with errors naming file:line:column): at
// most 32 declared parameters and 64 per instance, 64 instances, degree 64 for coefficient
// lists, 32 terms, 2000 characters per expression, 300 digits per number, 1 MB per file.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "proofs/claim.hpp"
#include "proofs/formula_eval.hpp"
#include "proofs/scaling.hpp"
#include "proofs/symmetry.hpp"
#include "proofs/verify.hpp"

namespace stabgeom::proofs {

// One claim file, judged as parts: one per instance of a degree family (n = 3, 4, ...),
// and, where the conclusion is an "iff", each of its two directions separately. A file
// without either is one part, the claim itself.
// What one part states, for the decision procedures (proofs/solve.hpp): the resolved
// formulas of its instance. The pointers live as long as `keep`.
struct Statement {
  const formula::Scope* scope = nullptr;
  const formula::Instance* instance = nullptr;
  std::vector<const formula::Node*> hypotheses;  // all must hold
  const formula::Node* conclusion = nullptr;
  const formula::Plane* plane = nullptr;  // what region predicates look at ([plane] or [section])
  // A declared [scaling], checked invariant at this instance: the provers decide the
  // normalised form (proofs/scaling.hpp), which holds beyond the box. Null: none declared.
  std::shared_ptr<const Scaling> scaling;
  // A declared [symmetry], checked at this instance (proofs/symmetry.hpp): the part is
  // conjunct `conjunct` of the conclusion, and judge_file_parts proves it from another
  // conjunct's proof where the symmetry links them. Null: none declared.
  std::shared_ptr<const Symmetry> symmetry;
  std::size_t conjunct = 0;
  std::shared_ptr<const void> keep;
};

struct FileClaim {
  struct Part {
    std::string label;      // "n = 5, =>": the instance and the direction ("" for none)
    std::string direction;  // "", "=>" or "<="
    Claim claim;
    Statement statement;
    // The part proves the claim's lemma (lemma = "..."): a counterexample to it refutes the
    // lemma, not the claim, whose verdict is then inconclusive.
    bool lemma = false;
  };
  struct Instance {
    std::string label;  // "n = 5", or "" for a claim without families
    std::vector<std::pair<std::string, long>> families;
    Claim whole;        // the whole claim at this instance: what `check --params` evaluates
    std::vector<Part> parts;
  };
  Claim claim;  // instances.front().whole: the claim itself, for a file of one instance
  std::vector<Instance> instances;
  std::string path;
  std::optional<Outcome> expect;  // confirmed or refuted (never inconclusive)
  // The one degree n the claim is stated at, for a claim without a degree family (`degree =`;
  // what a claim that names it as a form takes its proof for).
  std::optional<long> degree;
  // Hand-derived instances ([[checks]]): a point, the expected truths, and how they were
  // derived by hand, independently of the claim language's evaluation (tested).
  struct Check {
    std::string params;
    Truth hypothesis = Truth::unknown, conclusion = Truth::unknown;
    std::string derivation;
  };
  std::vector<Check> checks;
  // The built-in claims this one's argument rests on (uses = [...] in [claim]): its lemmas,
  // cited. A run counts them where a proof store proves every part of each (forms.hpp: an
  // every-n form argues a degree only then); the provers do not add them to its queries.
  std::vector<std::string> uses;

  // The instance that a "name=value,..." point belongs to (by its family parameters).
  const Claim& instance_for(std::string_view params) const;
};

// Judges every part with `judge` and combines them: the claim's verdict is the worst part's
// (refuted, then inconclusive, then confirmed by its weakest strength), with that part's
// certificate, and Verdict::parts lists every part's verdict (for a file of more than one
// part). `worst` receives the claim that the certificate and representative belong to.
Verdict judge_file_claim(const FileClaim& f, const std::function<Verdict(const Claim&)>& judge, const Claim*& worst);
// The same with a judge that sees the whole part (its statement, for the provers).
Verdict judge_file_parts(const FileClaim& f, const std::function<Verdict(const FileClaim::Part&)>& judge,
                         const Claim*& worst);

// What a proof of the part shows, for its verdict: "the negation (some point of the box ...)
// is unsatisfiable", or for a scale-normalised part the form, its domain, and why that
// covers the box. And the form with its domain alone (Verdict::normalised; "" for none).
std::string negation_proved(const FileClaim::Part& part);
std::string normalised_form(const FileClaim::Part& part);

// Loads claim files, all or nothing: the first malformed file throws Error
// (bad-claim-file) naming "path:line:column", the reason and what was expected.
std::vector<FileClaim> load_claim_files(const std::vector<std::string>& paths);

// Loads one claim file from its text (`path` only names it in errors): for tests and
// the fuzz target. `builtin`: a data file of the catalogue, whose id is a built-in id and
// whose re-check commands name the id, not the file.
FileClaim load_claim_text(const std::string& text, const std::string& path, bool builtin = false);

}  // namespace stabgeom::proofs
