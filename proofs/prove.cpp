#include "proofs/prove.hpp"

#include <algorithm>
#include <functional>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <stdexcept>
#include <tuple>

#include <unistd.h>

#include "geom/error.hpp"
#include "geom/stop.hpp"
#include "proofs/certify.hpp"
#include "proofs/enum_names.hpp"
#include "proofs/hermite.hpp"
#include "proofs/search.hpp"

namespace stabgeom::proofs {
namespace {

std::string secs(double s) {
  char b[32];
  std::snprintf(b, sizeof b, "%.2f s", s);
  return b;
}

constexpr NameTable<Backend, 3> kBackendNames{{{Backend::z3, "z3"}, {Backend::qepcad, "qepcad"}, {Backend::all, "all"}}};

class Z3Prover final : public Prover {
 public:
  explicit Z3Prover(solve::Encoding e) : encoding_(e) {}
  std::string backend() const override { return solve::z3_version(); }
  std::string_view kind() const override { return "z3"; }
  solve::Encoding encoding() const override { return encoding_; }
  solve::Attempt answer(const FileClaim::Part& part, const Budget& budget) const override {
    return solve::prove_part(part, encoding_, budget.seconds, budget.rlimit);
  }

 private:
  solve::Encoding encoding_;
};

class QepcadProver final : public Prover {
 public:
  std::string backend() const override {
    const std::string version = solve::qepcad_version();
    return version.empty() ? "qepcad" : version;
  }
  std::string_view kind() const override { return "qepcad"; }
  solve::Encoding encoding() const override { return solve::Encoding::lienard_chipart; }
  solve::Attempt answer(const FileClaim::Part& part, const Budget& budget) const override {
    return solve::qepcad_part(part, budget.seconds);
  }
};

}  // namespace

std::string_view to_string(Backend b) { return name_in(kBackendNames, b); }
std::optional<Backend> backend_named(std::string_view name) { return value_in(kBackendNames, name); }

std::string backend_usage() {
  std::string out;
  for (std::size_t k = 0; k < kBackendNames.size(); ++k)
    out += (k == 0 ? "" : k + 1 == kBackendNames.size() ? " or " : ", ") + std::string(kBackendNames[k].second);
  return out;
}

std::shared_ptr<const Prover> z3_prover(solve::Encoding e) { return std::make_shared<Z3Prover>(e); }
std::shared_ptr<const Prover> qepcad_prover() { return std::make_shared<QepcadProver>(); }

Strategy Strategy::ask(std::shared_ptr<const Prover> p) {
  STABGEOM_CHECK(p != nullptr, "a strategy asks a prover");
  Strategy s;
  s.kind_ = Kind::ask, s.prover_ = std::move(p);
  return s;
}

Strategy Strategy::race(std::vector<Strategy> members) {
  Strategy s;
  s.kind_ = Kind::race, s.members_ = std::move(members);
  return s;
}

Strategy Strategy::unless_sat(Strategy first, Strategy then) {
  Strategy s;
  s.kind_ = Kind::unless_sat, s.members_ = {std::move(first), std::move(then)};
  return s;
}

Strategy Strategy::try_for(Strategy inner, double seconds) {
  STABGEOM_CHECK(seconds > 0, "try_for takes a positive time");
  Strategy s;
  s.kind_ = Kind::try_for, s.members_ = {std::move(inner)}, s.seconds_ = seconds;
  return s;
}

// Flattens a strategy depth first: every prover once, in member order, with the guards
// and time limit it inherits from the combinators around it.
struct StepBuilder {
  std::vector<Step> out;
  void add(const Strategy& s, const Budget& budget, const std::vector<std::size_t>& guard) {
    switch (s.kind_) {
      case Strategy::Kind::ask: out.push_back({s.prover_, budget, guard}); return;
      case Strategy::Kind::race:
        for (const Strategy& m : s.members_) add(m, budget, guard);
        return;
      case Strategy::Kind::unless_sat: {
        const std::size_t first = out.size();
        add(s.members_[0], budget, guard);
        std::vector<std::size_t> then_guard = guard;
        for (std::size_t k = first; k < out.size(); ++k) then_guard.push_back(k);
        add(s.members_[1], budget, then_guard);
        return;
      }
      case Strategy::Kind::try_for: add(s.members_[0], {std::min(budget.seconds, s.seconds_), budget.rlimit}, guard); return;
    }
  }
};

std::vector<Step> steps(const Strategy& s, const Budget& budget) {
  StepBuilder b;
  b.add(s, budget, {});
  return std::move(b.out);
}

Budget budget_of(const ProveOptions& o) { return {o.timeout, o.rlimit}; }

void check_timeout(double seconds, const std::string& option, const std::string& read) {
  if (!(seconds > 0) || seconds > 3600)
    fail("bad-usage", option, read, "out of range", "0 < S <= 3600 seconds per encoding and part");
}

Strategy portfolio(Backend backend) {
  std::vector<Strategy> z3;
  if (backend != Backend::qepcad)
    for (const auto e : {solve::Encoding::lienard_chipart, solve::Encoding::routh}) z3.push_back(Strategy::ask(z3_prover(e)));
  if (backend == Backend::z3) return Strategy::race(std::move(z3));
  if (backend == Backend::qepcad) return Strategy::ask(qepcad_prover());
  return Strategy::unless_sat(Strategy::race(std::move(z3)), Strategy::ask(qepcad_prover()));
}

Strategy strategy_of(const ProveOptions& o) { return o.strategy ? *o.strategy : portfolio(o.backend); }

Answered ask(const FileClaim::Part& part, const Step& step) {
  Answered a{step.prover->backend(), step.prover->answer(part, step.budget)};
  poll_stop();  // a stop interrupts the solver: its "unknown" is no answer to keep
  return a;
}

bool asked(const Step& step, const std::vector<std::optional<Answered>>& by_step) {
  for (const std::size_t k : step.unless_sat_of) {
    STABGEOM_CHECK(k < by_step.size(), "a step waits for a step before it");
    if (by_step[k] && by_step[k]->attempt.answer == solve::Answer::sat) return false;
  }
  return true;
}

std::string save_disagreement(const Disagreement& d) {
  const char* tmp = std::getenv("TMPDIR");
  std::string dir = std::string(tmp && *tmp ? tmp : "/tmp") + "/stabgeom-disagreement-XXXXXX";
  if (!::mkdtemp(dir.data())) return "(could not be saved)";
  for (const SolverInput& in : d.inputs) {
    const bool q = in.format == "qepcad";
    const std::string name = dir + "/" + (q ? "qepcad" : "z3") + "." + in.encoding + (q ? ".qepcad" : ".smt2");
    if (std::FILE* f = std::fopen(name.c_str(), "w")) std::fputs(in.text.c_str(), f), std::fclose(f);
  }
  return dir;
}

Verdict prove_part(const FileClaim::Part& part, const ProveOptions& o, std::vector<SolverInput>* inputs) {
  const std::vector<Step> plan = steps(strategy_of(o), budget_of(o));
  std::vector<std::optional<Answered>> said(plan.size());
  for (std::size_t k = 0; k < plan.size(); ++k)
    if (asked(plan[k], said)) said[k] = ask(part, plan[k]);
  std::vector<Answered> answers;
  for (auto& a : said)
    if (a) answers.push_back(std::move(*a));
  try {
    return conclude(part, o, answers, inputs);
  } catch (const Disagreement& d) {
    throw InternalError(std::string(d.what()) + "; both inputs are in " + save_disagreement(d));
  }
}

Verdict conclude(const FileClaim::Part& part, const ProveOptions& o, const std::vector<Answered>& answers,
                 std::vector<SolverInput>* inputs, const Verdict* sampled) {
  // Under a resource limit the work is named, not the seconds: the same bytes everywhere
  // (unless the wall-clock cap cut an attempt first, which is then said).
  const bool effort = o.rlimit > 0;
  auto cost = [effort, rlimit = o.rlimit](const solve::Attempt& a) {
    if (!effort || a.qepcad_cells > 0) return secs(a.seconds);
    // z3 does not count every step of nlsat's algebra against its limit, so the cap can end
    // an attempt first, and on a loaded machine a little sooner than on an idle one. An
    // attempt without an answer says the same words whichever ended it, so that the output
    // does not depend on the machine's load; an answer names the work it took.
    if (a.answer == solve::Answer::unknown || a.cut)
      return "its effort (rlimit " + std::to_string(rlimit) + ") or its cap (--timeout), whichever came first";
    return "rlimit " + std::to_string(a.effort);
  };
  // Every proof is re-checked by the other answers; a refutation by a ground formula too.
  struct Tried {
    std::string backend;
    solve::Attempt a;
    std::function<std::string(const solve::Attempt&)> cost;
    std::string who() const { return backend + " (" + std::string(solve::to_string(a.encoding)) + ")"; }
    std::string said() const {
      return who() + ": " + std::string(solve::to_string(a.answer)) + " after " + cost(a) +
             (a.note.empty() ? "" : " (" + a.note + ")");
    }
    bool proves() const { return a.answer == solve::Answer::unsat; }
    bool refutes() const { return a.answer == solve::Answer::sat || a.answer == solve::Answer::exists; }
  };
  std::vector<Tried> tried;
  for (const Answered& x : answers) {
    tried.push_back({x.backend, x.attempt, cost});
    if (!inputs) continue;
    if (!x.attempt.smt2.empty())
      inputs->push_back({part.label, std::string(solve::to_string(x.attempt.encoding)), "smt2", x.attempt.smt2});
    if (!x.attempt.qepcad.empty())
      inputs->push_back({part.label, std::string(solve::to_string(x.attempt.encoding)), "qepcad", x.attempt.qepcad,
                         x.attempt.qepcad_cells});
  }
  const Tried* proof = nullptr;
  const Tried* model = nullptr;   // a counterexample the exact evaluator confirmed
  const Tried* exists = nullptr;  // QEPCAD B: one exists
  for (const Tried& t : tried) {
    if (t.proves() && !proof) proof = &t;
    if (t.a.answer == solve::Answer::sat && !model) model = &t;
    // QEPCAD B's "one exists" of a scale-normalised form may lie off the box: it says nothing there.
    if (t.a.answer == solve::Answer::exists && !exists && !part.statement.scaling) exists = &t;
  }
  // A proof beside a counterexample: one back-end or encoding is wrong.
  if (proof && (model || exists)) {
    const Tried& other = model ? *model : *exists;
    std::vector<SolverInput> both;
    for (const Tried* t : {proof, &other}) {
      const bool q = !t->a.qepcad.empty();
      both.push_back({part.label, std::string(solve::to_string(t->a.encoding)), q ? "qepcad" : "smt2",
                      q ? t->a.qepcad : t->a.smt2, t->a.qepcad_cells});
    }
    throw Disagreement("the decision procedures disagree on " + part.claim.id +
                           (part.label.empty() ? "" : " (" + part.label + ")") + ": " + proof->said() + "; " + other.said(),
                       std::move(both));
  }
  // QEPCAD B's "a counterexample exists" where the conclusion has a positivity or a Hermite
  // certificate (which judge_file_parts applies): one of them is wrong.
  if (exists && !proof && !model)
    if (const std::optional<SolverFreeCertificate> c = solver_free_certificate(part)) {
      const bool q = !exists->a.qepcad.empty();
      throw Disagreement("the decision procedures disagree on " + part.claim.id +
                             (part.label.empty() ? "" : " (" + part.label + ")") + ": " + exists->said() +
                             "; but its conclusion has a " + c->backend + " (" + c->text + ")",
                         {{part.label, std::string(solve::to_string(exists->a.encoding)), q ? "qepcad" : "smt2",
                           q ? exists->a.qepcad : exists->a.smt2, exists->a.qepcad_cells}});
    }
  auto others = [&](const Tried* winner, bool (Tried::*agrees)() const) {
    std::vector<std::string> agreed;
    std::string text;
    for (const Tried& t : tried) {
      if (&t == winner) continue;
      if ((t.*agrees)()) agreed.push_back(t.who());
      text += (text.empty() ? "" : "; ") + ((t.*agrees)() ? "agreed: " + t.who() + " in " + cost(t.a) : "not re-checked: " + t.said());
    }
    return std::make_pair(agreed, text);
  };
  Verdict v;
  if (proof) {
    v.id = part.claim.id;
    v.verdict = Outcome::confirmed;
    v.strength = Strength::proved;
    v.method = Method::prove;
    if (sampled && sampled->verdict == Outcome::refuted)
      throw InternalError(proof->said() + " proved " + part.claim.id + (part.label.empty() ? "" : " (" + part.label + ")") +
                          ", which a certified counterexample refutes (" + sampled->certificate->recheck + ")");
    v.backend = proof->backend;
    v.encoding = std::string(solve::to_string(proof->a.encoding));
    v.seconds = effort ? 0 : proof->a.seconds;
    v.effort = proof->a.effort;
    std::tie(v.agreed, v.confirmation) = others(proof, &Tried::proves);
    v.normalised = normalised_form(part);
    v.reason = proof->backend + " proved it: " + negation_proved(part) + " in the " + v.encoding + " encoding (" + cost(proof->a) + "); " +
               (v.confirmation.empty() ? "no other back-end was asked" : v.confirmation) +
               (sampled ? "; the sampling cross-checked it: " + sampled->reason : std::string());
    v.seed = o.seed, v.budget = o.budget;
    return v;
  }
  if (model) {
    v.id = part.claim.id;
    v.verdict = Outcome::refuted;
    v.method = Method::prove;
    v.backend = model->backend;
    v.encoding = std::string(solve::to_string(model->a.encoding));
    v.seconds = effort ? 0 : model->a.seconds;
    v.effort = model->a.effort;
    v.found = certificate_at(part.claim, *model->a.model);
    v.certificate = certificate_at(part.claim, shrink(part.claim, *model->a.model));
    // No refutation rests only on the code that found it: the other encoding, as a ground
    // formula at the certificate's point, and QEPCAD B's own answer where it gave one.
    const solve::Encoding other =
        model->a.encoding == solve::Encoding::routh ? solve::Encoding::lienard_chipart : solve::Encoding::routh;
    const bool ground = solve::ground_violation(part, v.certificate->point, other);
    v.confirmation = std::string(ground ? "re-checked" : "NOT re-checked") + " by z3 as a ground formula in the " +
                     std::string(solve::to_string(other)) + " encoding";
    if (ground) v.agreed.push_back(solve::z3_version() + " (" + std::string(solve::to_string(other)) + ", ground)");
    if (exists) {
      v.agreed.push_back(exists->who());
      v.confirmation += "; " + exists->who() + " agrees that a counterexample exists";
    }
    v.reason = v.certificate->evaluation.detail + "; a model of " + v.backend + " (" + v.encoding + ", " + cost(model->a) +
               "), rationalised and re-checked exactly; " + v.confirmation;
    v.seed = o.seed, v.budget = o.budget;
    return v;
  }
  // No proof and no model: the sampling verdict stands, with the procedures' reasons. A
  // QEPCAD B "a counterexample exists" without one found is no confirmation.
  v = sampled ? *sampled : verify_search(part.claim, {o.seed, o.budget, o.threads, 0, nullptr, false});
  v.backend = tried.empty() ? "" : tried.front().backend;
  std::string said;
  for (const Tried& t : tried) said += (said.empty() ? "" : "; ") + t.said();
  if (exists && v.verdict == Outcome::confirmed) {
    v.verdict = Outcome::inconclusive;
    v.strength = Strength::none;
    v.reason = exists->who() + " decides that a counterexample exists, but the sampling found none (" + v.reason + ")";
  }
  v.reason += "; the decision procedures did not decide it: " + said;
  return v;
}

Verdict prove_file_claim(const FileClaim& f, const ProveOptions& o, const Claim*& worst, std::vector<SolverInput>* inputs) {
  return judge_file_parts(f, [&](const FileClaim::Part& p) { return prove_part(p, o, inputs); }, worst);
}

}  // namespace stabgeom::proofs
