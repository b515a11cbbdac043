#include "proofs/prove.hpp"

#include <cstdio>
#include <cstdlib>
#include <stdexcept>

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

std::string said(const solve::Attempt& a) {
  return std::string(solve::to_string(a.encoding)) + ": " + std::string(solve::to_string(a.answer)) + " after " +
         secs(a.seconds) + (a.note.empty() ? "" : " (" + a.note + ")");
}

}  // namespace

Verdict prove_part(const FileClaim::Part& part, const ProveOptions& o, std::vector<SolverInput>* inputs) {
  const std::string backend = solve::z3_version();
  const solve::Encoding order[] = {solve::Encoding::lienard_chipart, solve::Encoding::routh};
  std::vector<solve::Attempt> tried;
  for (const auto e : order) {
    tried.push_back(solve::prove_part(part, e, o.timeout));
    if (inputs && !tried.back().smt2.empty())
      inputs->push_back({part.label, std::string(solve::to_string(e)), tried.back().smt2});
  }
  const solve::Attempt& first = tried[0];
  const solve::Attempt& second = tried[1];
  auto decided = [](const solve::Attempt& a) { return a.answer == solve::Answer::unsat || a.answer == solve::Answer::sat; };
  // A proof and a certified counterexample at once: one encoding is wrong.
  if (decided(first) && decided(second) && first.answer != second.answer) {
    // Both inputs are kept for whoever debugs it, outside any report.
    char dir[] = "/tmp/stabgeom-disagreement-XXXXXX";
    std::string where = "(could not be saved)";
    if (::mkdtemp(dir)) {
      where = dir;
      for (const auto* a : {&first, &second}) {
        std::FILE* f = std::fopen((where + "/" + std::string(solve::to_string(a->encoding)) + ".smt2").c_str(), "w");
        if (f) std::fputs(a->smt2.c_str(), f), std::fclose(f);
      }
    }
    throw std::logic_error("the decision procedure's two encodings disagree on " + part.claim.id +
                           (part.label.empty() ? "" : " (" + part.label + ")") + ": " + said(first) + "; " + said(second) +
                           "; both inputs are in " + where);
  }
  Verdict v;
  const solve::Attempt* win = decided(first) ? &first : decided(second) ? &second : nullptr;
  if (win && win->answer == solve::Answer::unsat) {
    const solve::Attempt& other = win == &first ? second : first;
    v.id = part.claim.id;
    v.verdict = "confirmed";
    v.strength = "proved";
    v.method = "prove";
    v.backend = backend;
    v.encoding = std::string(solve::to_string(win->encoding));
    v.seconds = win->seconds;
    v.confirmation = other.answer == solve::Answer::unsat
                         ? "confirmed by the " + std::string(solve::to_string(other.encoding)) + " encoding in " + secs(other.seconds)
                         : "not confirmed: " + said(other);
    v.reason = backend + " (nlsat) proved it: the negation (some point of the box satisfies the hypotheses and "
               "violates the conclusion) is unsatisfiable in the " + v.encoding + " encoding (" + secs(v.seconds) + "); " +
               v.confirmation;
    v.seed = o.seed, v.budget = o.budget;
    return v;
  }
  if (win && win->answer == solve::Answer::sat) {
    v.id = part.claim.id;
    v.verdict = "refuted";
    v.method = "prove";
    v.backend = backend;
    v.encoding = std::string(solve::to_string(win->encoding));
    v.seconds = win->seconds;
    v.found = certificate_at(part.claim, *win->model);
    v.certificate = certificate_at(part.claim, shrink(part.claim, *win->model));
    // No refutation rests only on the code that found it: the other encoding, as a ground
    // formula at the certificate's point.
    const solve::Encoding other = win->encoding == solve::Encoding::routh ? solve::Encoding::lienard_chipart : solve::Encoding::routh;
    const bool ground = solve::ground_violation(part, v.certificate->point, other);
    v.confirmation = std::string(ground ? "re-checked" : "NOT re-checked") + " by z3 as a ground formula in the " +
                     std::string(solve::to_string(other)) + " encoding";
    v.reason = v.certificate->evaluation.detail + "; a model of " + backend + " (" + v.encoding + ", " + secs(v.seconds) +
               "), rationalised and re-checked exactly; " + v.confirmation;
    v.seed = o.seed, v.budget = o.budget;
    return v;
  }
  // Neither decided: the sampling verdict stands, with the procedures' reasons.
  v = verify_search(part.claim, {o.seed, o.budget, o.threads, 0, nullptr, false});
  v.backend = backend;
  v.reason += "; the decision procedure did not decide it: " + said(first) + "; " + said(second);
  return v;
}

Verdict prove_file_claim(const FileClaim& f, const ProveOptions& o, const Claim*& worst, std::vector<SolverInput>* inputs) {
  return judge_file_parts(f, [&](const FileClaim::Part& p) { return prove_part(p, o, inputs); }, worst);
}

}  // namespace stabgeom::proofs
