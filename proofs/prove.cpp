#include "proofs/prove.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <stdexcept>
#include <tuple>

#include <unistd.h>

#include "geom/error.hpp"
#include "proofs/certify.hpp"
#include "proofs/search.hpp"

namespace stabgeom::proofs {
namespace {

std::string secs(double s) {
  char b[32];
  std::snprintf(b, sizeof b, "%.2f s", s);
  return b;
}

}  // namespace

std::vector<Prover> portfolio(const ProveOptions& o) {
  std::vector<Prover> p;
  if (o.backend != Backend::qepcad)
    for (const auto e : {solve::Encoding::lienard_chipart, solve::Encoding::routh}) p.push_back({Backend::z3, e});
  if (o.backend != Backend::z3) p.push_back({Backend::qepcad, solve::Encoding::lienard_chipart});
  return p;
}

Answered ask(const FileClaim::Part& part, const Prover& p, double timeout) {
  if (p.backend == Backend::qepcad) {
    const std::string version = solve::qepcad_version();
    return {version.empty() ? "qepcad" : version, solve::qepcad_part(part, timeout)};
  }
  return {solve::z3_version(), solve::prove_part(part, p.encoding, timeout)};
}

std::vector<std::size_t> waits_for(const std::vector<Prover>& portfolio, std::size_t k) {
  std::vector<std::size_t> w;
  if (portfolio.at(k).backend == Backend::qepcad)
    for (std::size_t i = 0; i < k; ++i)
      if (portfolio[i].backend == Backend::z3) w.push_back(i);
  return w;
}

bool asked(const Prover& p, const std::vector<Answered>& waited) {
  return p.backend != Backend::qepcad ||
         std::none_of(waited.begin(), waited.end(), [](const Answered& a) { return a.attempt.answer == solve::Answer::sat; });
}

Verdict prove_part(const FileClaim::Part& part, const ProveOptions& o, std::vector<SolverInput>* inputs) {
  const std::vector<Prover> provers = portfolio(o);
  std::vector<std::optional<Answered>> said(provers.size());
  for (std::size_t k = 0; k < provers.size(); ++k) {
    std::vector<Answered> waited;
    for (const auto i : waits_for(provers, k)) waited.push_back(*said[i]);  // asked: every z3 prover is
    if (asked(provers[k], waited)) said[k] = ask(part, provers[k], o.timeout);
  }
  std::vector<Answered> answers;
  for (auto& a : said)
    if (a) answers.push_back(std::move(*a));
  return conclude(part, o, answers, inputs);
}

Verdict conclude(const FileClaim::Part& part, const ProveOptions& o, const std::vector<Answered>& answers,
                 std::vector<SolverInput>* inputs) {
  // Every proof is re-checked by the other answers; a refutation by a ground formula too.
  struct Tried {
    std::string backend;
    solve::Attempt a;
    std::string who() const { return backend + " (" + std::string(solve::to_string(a.encoding)) + ")"; }
    std::string said() const {
      return who() + ": " + std::string(solve::to_string(a.answer)) + " after " + secs(a.seconds) +
             (a.note.empty() ? "" : " (" + a.note + ")");
    }
    bool proves() const { return a.answer == solve::Answer::unsat; }
    bool refutes() const { return a.answer == solve::Answer::sat || a.answer == solve::Answer::exists; }
  };
  std::vector<Tried> tried;
  for (const Answered& x : answers) {
    tried.push_back({x.backend, x.attempt});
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
    if (t.a.answer == solve::Answer::exists && !exists) exists = &t;
  }
  // A proof beside a counterexample: one back-end or encoding is wrong.
  if (proof && (model || exists)) {
    const Tried& other = model ? *model : *exists;
    // Both inputs are kept for whoever debugs it, outside any report.
    char dir[] = "/tmp/stabgeom-disagreement-XXXXXX";
    std::string where = "(could not be saved)";
    if (::mkdtemp(dir)) {
      where = dir;
      for (const Tried* t : {proof, &other}) {
        const bool q = !t->a.qepcad.empty();
        const std::string name = where + "/" + (q ? "qepcad" : "z3") + "." + std::string(solve::to_string(t->a.encoding)) +
                                 (q ? ".qepcad" : ".smt2");
        if (std::FILE* f = std::fopen(name.c_str(), "w")) std::fputs((q ? t->a.qepcad : t->a.smt2).c_str(), f), std::fclose(f);
      }
    }
    throw InternalError("the decision procedures disagree on " + part.claim.id +
                           (part.label.empty() ? "" : " (" + part.label + ")") + ": " + proof->said() + "; " + other.said() +
                           "; both inputs are in " + where);
  }
  auto others = [&](const Tried* winner, bool (Tried::*agrees)() const) {
    std::vector<std::string> agreed;
    std::string text;
    for (const Tried& t : tried) {
      if (&t == winner) continue;
      if ((t.*agrees)()) agreed.push_back(t.who());
      text += (text.empty() ? "" : "; ") + ((t.*agrees)() ? "agreed: " + t.who() + " in " + secs(t.a.seconds) : "not re-checked: " + t.said());
    }
    return std::make_pair(agreed, text);
  };
  Verdict v;
  if (proof) {
    v.id = part.claim.id;
    v.verdict = Outcome::confirmed;
    v.strength = Strength::proved;
    v.method = "prove";
    v.backend = proof->backend;
    v.encoding = std::string(solve::to_string(proof->a.encoding));
    v.seconds = proof->a.seconds;
    std::tie(v.agreed, v.confirmation) = others(proof, &Tried::proves);
    v.reason = proof->backend + " proved it: the negation (some point of the box satisfies the hypotheses and "
               "violates the conclusion) is unsatisfiable in the " + v.encoding + " encoding (" + secs(v.seconds) + "); " +
               (v.confirmation.empty() ? "no other back-end was asked" : v.confirmation);
    v.seed = o.seed, v.budget = o.budget;
    return v;
  }
  if (model) {
    v.id = part.claim.id;
    v.verdict = Outcome::refuted;
    v.method = "prove";
    v.backend = model->backend;
    v.encoding = std::string(solve::to_string(model->a.encoding));
    v.seconds = model->a.seconds;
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
    v.reason = v.certificate->evaluation.detail + "; a model of " + v.backend + " (" + v.encoding + ", " + secs(v.seconds) +
               "), rationalised and re-checked exactly; " + v.confirmation;
    v.seed = o.seed, v.budget = o.budget;
    return v;
  }
  // No proof and no model: the sampling verdict stands, with the procedures' reasons. A
  // QEPCAD B "a counterexample exists" without one found is no confirmation.
  v = verify_search(part.claim, {o.seed, o.budget, o.threads, 0, nullptr, false});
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
