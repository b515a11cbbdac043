// stabgeom prove: claims decided by the decision procedures (solve.hpp), each proof
// re-checked by the others, each refutation certified by the exact evaluator and
// re-checked by the other encoding as a ground formula. Where the procedures give up (or
// cannot encode the claim) the sampling verdict stands, and the verdict says who gave up
// and after how long.
//
// The portfolio is a value (after Z3's tactics): provers combined by race, unless_sat and
// try_for. It is described once, by portfolio(); both the single process (prove_part) and
// a run's work units (run/prove_units.hpp, shared out over MPI) interpret that one
// description through steps().
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "geom/error.hpp"
#include "proofs/claim_file.hpp"
#include "proofs/solve.hpp"

namespace stabgeom::proofs {

// What one prover may spend on one part: wall-clock seconds (a cap), and where `rlimit` > 0
// z3's deterministic resource limit, which makes the answer the same on every machine.
struct Budget {
  double seconds = 20;
  long rlimit = 0;
};

// A decision procedure with one configuration: what `answer` says of one part.
class Prover {
 public:
  virtual ~Prover() = default;
  // The back-end and its version, as verdicts name it: "z3 4.8.12", "qepcad B 1.74".
  virtual std::string backend() const = 0;
  // Its short name, for --backend and the run record: "z3", "qepcad".
  virtual std::string_view kind() const = 0;
  virtual solve::Encoding encoding() const = 0;
  // The answer within the budget (QEPCAD B takes no resource limit: its seconds alone).
  virtual solve::Attempt answer(const FileClaim::Part& part, const Budget& budget) const = 0;
};
// Z3's nlsat on one encoding of stability; QEPCAD B on the Lienard-Chipart one.
std::shared_ptr<const Prover> z3_prover(solve::Encoding e);
std::shared_ptr<const Prover> qepcad_prover();

// A portfolio, built from provers by combinators:
//   ask(p)               one prover;
//   race({a, b, ...})    every member answers, independently of the others (side by side
//                        on the ranks of an MPI job); in the verdict the first proof or
//                        certified model in member order decides and the rest re-check it;
//   unless_sat(a, b)     b is asked only where no answer of a is a certified model (a
//                        refutation is re-checked as a ground formula instead);
//   try_for(a, seconds)  a within its own time limit (at most the run's).
class Strategy {
 public:
  static Strategy ask(std::shared_ptr<const Prover> p);
  static Strategy race(std::vector<Strategy> members);
  static Strategy unless_sat(Strategy first, Strategy then);
  static Strategy try_for(Strategy s, double seconds);

 private:
  enum class Kind { ask, race, unless_sat, try_for };
  Kind kind_ = Kind::ask;
  std::shared_ptr<const Prover> prover_;
  std::vector<Strategy> members_;
  double seconds_ = 0;
  friend struct StepBuilder;
};

// A strategy flattened: the provers it asks, in the order their answers are combined.
struct Step {
  std::shared_ptr<const Prover> prover;
  Budget budget;  // the run's, with a try_for's seconds where smaller
  // The steps whose answers this one waits for; it is asked only where none of them is a
  // certified model (unless_sat). Indices smaller than its own.
  std::vector<std::size_t> unless_sat_of;
};
std::vector<Step> steps(const Strategy& s, const Budget& budget);

enum class Backend { z3, qepcad, all };
// "z3", "qepcad", "all": the names of --backend.
std::string_view to_string(Backend b);
std::optional<Backend> backend_named(std::string_view name);
// "z3, qepcad or all": what --backend takes, from the same table.
std::string backend_usage();

struct ProveOptions {
  double timeout = 20;   // seconds per encoding and part
  // z3's deterministic resource limit per encoding and part (--prove-effort); 0: none, the
  // timeout alone bounds it. With a limit, verdicts name the work spent, not the seconds,
  // so that the same input gives the same bytes on any machine.
  long rlimit = 0;
  Backend backend = Backend::all;
  std::uint64_t seed = 1;
  long budget = 200;     // the sampling verdict's, where the procedures give up
  int threads = 0;
  // The portfolio; unset: portfolio(backend). Tests give one with a lying prover.
  std::optional<Strategy> strategy;
};

// The range of --timeout: 0 < S <= 3600. Throws Error (bad-usage) naming `option` and
// `read` (what the user typed) otherwise.
void check_timeout(double seconds, const std::string& option, const std::string& read);

// The default portfolio of `backend`: race(Z3 on Lienard-Chipart, Z3 on Routh), then
// unless_sat QEPCAD B on Lienard-Chipart (those that `backend` allows).
Strategy portfolio(Backend backend);
// The budget of each step under `o`.
Budget budget_of(const ProveOptions& o);
// o.strategy, or portfolio(o.backend).
Strategy strategy_of(const ProveOptions& o);

// The solver inputs of a part, for a reader to rerun without stabgeom.
struct SolverInput {
  std::string label, encoding;
  std::string format;  // "smt2" (z3) or "qepcad" (QEPCAD B)
  std::string text;
  long qepcad_cells = 0;  // for QEPCAD B: the memory it was run with (+N)
};

// What one prover said of a part, and who it is ("z3 4.8.12", "qepcad B 1.74").
struct Answered {
  std::string backend;
  solve::Attempt attempt;
};
Answered ask(const FileClaim::Part& part, const Step& step);
// Whether `step` is asked, given the answers by step index (those it waits for are set).
bool asked(const Step& step, const std::vector<std::optional<Answered>>& by_step);

// One back-end or encoding proves what another refutes: a bug in one of them (or in
// stabgeom's encodings). Carries both solver inputs; run/ saves them for whoever debugs it.
// An InternalError: nothing that skips a bad point swallows it.
struct Disagreement : InternalError {
  Disagreement(const std::string& what, std::vector<SolverInput> both) : InternalError(what), inputs(std::move(both)) {}
  std::vector<SolverInput> inputs;
};
// Writes a disagreement's inputs into a new directory under the system's temporary one
// and returns its path ("(could not be saved)" where that fails).
std::string save_disagreement(const Disagreement& d);

// The part's verdict from the answers of the steps asked (in step order): a proof
// (confirmed, strength proved) re-checked by the other answers, a certified refutation
// re-checked as a ground formula, or, where no answer decides, the sampling verdict with
// every prover's reason. `sampled`: the part's sampling verdict where it was made (it then
// cross-checks a proof: a certified counterexample against one is an InternalError);
// null: the sampling runs here, where no answer decides. The solver inputs go to
// `inputs`, in the answers' order. Throws Disagreement when one answer proves what another
// refutes.
Verdict conclude(const FileClaim::Part& part, const ProveOptions& o, const std::vector<Answered>& answers,
                 std::vector<SolverInput>* inputs = nullptr, const Verdict* sampled = nullptr);

// Decides one part in this process: ask() each step of the strategy in turn (where
// asked()), then conclude() from the answers given. A Disagreement is rethrown as an
// InternalError naming the directory where save_disagreement put both inputs.
Verdict prove_part(const FileClaim::Part& part, const ProveOptions& o, std::vector<SolverInput>* inputs = nullptr);

// Every part of a claim stated in the claim language, combined as judge_file_claim does.
Verdict prove_file_claim(const FileClaim& f, const ProveOptions& o, const Claim*& worst,
                         std::vector<SolverInput>* inputs = nullptr);

}  // namespace stabgeom::proofs
