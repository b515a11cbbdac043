#include "proofs/forms.hpp"

#include <algorithm>

#include "geom/error.hpp"
#include "proofs/claim_file.hpp"
#include "proofs/hermite.hpp"

namespace stabgeom::proofs {
namespace {

std::string joined(const std::vector<std::string>& v) {
  std::string out;
  for (const auto& x : v) out += (out.empty() ? "" : ", ") + x;
  return out;
}

// A form's proof of its claim at one degree: every part of the form at that degree proved
// by the store, or by a certificate that needs no solver (redone here, as every run does).
struct FormProof {
  long n = 0;
  std::string via, backend;
  double seconds = 0;
  Strength strength = Strength::proved;  // argued: through an every-n form (Form::every_n_from)
  std::size_t certified = 0;             // parts proved by a certificate, not by the store
};

// Whether the store proves every part of the instance (under a [symmetry], some of them by a stored
// proof of their image), or a certificate does (hermite.hpp: solver_free_certificate), with the
// first proof's back-end and the seconds of all.
bool all_proved(const FileClaim::Instance& inst, const ProofStore& store, FormProof& p) {
  std::vector<bool> proved;
  for (const auto& part : inst.parts) {
    const ProofStore::Found found = store.lookup(part);
    proved.push_back(found.status == ProofStore::Found::Status::proved);
    if (proved.back()) {
      if (p.backend.empty()) p.backend = found.proof->backend;
      p.seconds += found.proof->seconds;
    } else if (const std::optional<SolverFreeCertificate> c = solver_free_certificate(part)) {
      proved.back() = true;
      ++p.certified;
      if (p.backend.empty()) p.backend = c->backend;
    }
  }
  bool all = !inst.parts.empty();
  for (std::size_t j = 0; j < proved.size(); ++j) {
    const Symmetry* s = inst.parts[j].statement.symmetry.get();
    all = all && (proved[j] || (s && proof_source(*s, j, proved)));
  }
  return all;
}

// Whether the store proves every part of every instance of `f`, and of every claim it uses,
// with the first proof's back-end and the seconds of all of `f`'s own parts in `p`.
bool proves_all(const FileClaim& f, const ProofStore& store, FormProof& p) {
  bool all = !f.instances.empty();
  for (const auto& inst : f.instances) all = all && all_proved(inst, store, p);
  return all && uses_proved(f, store);
}

// The claim that `f` uses as `id`: a data claim of the catalogue (claim files are checked
// when loaded, the catalogue's when it is made).
const FileClaim& used_claim(const FileClaim& f, const std::string& id) {
  const Claim* used = find_claim(id);
  STABGEOM_CHECK(used && used->parts, f.claim.id + " uses " + id + ", which is no data claim of the catalogue");
  return *used->parts;
}

}  // namespace

bool uses_proved(const FileClaim& f, const ProofStore& store) {
  FormProof ignored;
  for (const auto& id : f.uses)  // the catalogue's uses have no cycle (catalogue/data_claims.cpp)
    if (!proves_all(used_claim(f, id), store, ignored)) return false;
  return true;
}

namespace {

// An every-n form: every degree of the claim's own parameter from form.every_n_from on, argued
// when all of the form's parts are proved, and every claim that the form uses.
void every_n_proofs(const Claim& claim, const Form& form, const FileClaim& f, const ProofStore& store,
                    std::vector<FormProof>& out, std::vector<long>& degrees) {
  const std::optional<std::size_t> own = degree_parameter(claim);
  STABGEOM_CHECK(own.has_value(), claim.id + " names an every-n form " + form.id + " but has no degree parameter");
  const Parameter& n = claim.parameters[*own];
  STABGEOM_CHECK(n.lo >= Q(*form.every_n_from), claim.id + "'s degrees start below where its every-n form " + form.id + " holds");
  FormProof p{0, form.id, "", 0, Strength::argued};
  const bool all = proves_all(f, store, p);
  for (long k = n.lo.get_num().get_si(); Q(k) <= n.hi; ++k) {  // an integer parameter: lo is an integer
    degrees.push_back(k);
    if (!all) continue;
    p.n = k;
    out.push_back(p);
  }
}

// The degree of a form's instance: its one family's value, or the degree a form without
// families is stated at (FileClaim::degree).
std::optional<long> degree_of(const FileClaim& form, const FileClaim::Instance& inst) {
  if (inst.families.size() == 1) return inst.families.front().second;
  if (inst.families.empty()) return form.degree;
  return std::nullopt;
}

std::vector<FormProof> form_proofs(const Claim& claim, const ProofStore& store, std::vector<long>& degrees) {
  std::vector<FormProof> out;
  const std::optional<std::size_t> own = degree_parameter(claim);
  for (const Form& form : claim.forms) {
    const Claim* f = find_claim(form.id);
    STABGEOM_CHECK(f && f->parts, claim.id + " names a form " + form.id + " that is no data claim of the catalogue");
    if (form.every_n_from) {
      every_n_proofs(claim, form, *f->parts, store, out, degrees);
      continue;
    }
    for (const auto& inst : f->parts->instances) {
      const std::optional<long> n = degree_of(*f->parts, inst);
      STABGEOM_CHECK(n.has_value(), claim.id + "'s form " + form.id + " has no one degree per instance");
      if (!form.degrees.empty() && std::find(form.degrees.begin(), form.degrees.end(), *n) == form.degrees.end()) continue;
      if (own && (Q(*n) < claim.parameters[*own].lo || Q(*n) > claim.parameters[*own].hi)) continue;
      degrees.push_back(*n);
      FormProof p{*n, form.id, "", 0};
      if (all_proved(inst, store, p)) out.push_back(p);
    }
  }
  std::sort(degrees.begin(), degrees.end());
  degrees.erase(std::unique(degrees.begin(), degrees.end()), degrees.end());
  return out;
}

}  // namespace

Verdict with_forms(const Claim& claim, Verdict own, const ProofStore& store) {
  if (claim.forms.empty() || own.interrupted) return own;
  std::vector<long> form_degrees;
  const std::vector<FormProof> proofs = form_proofs(claim, store, form_degrees);
  if (proofs.empty()) return own;
  std::vector<DegreeVerdict> degrees = degrees_of(own);
  if (degrees.empty())  // a claim of fixed degree: its whole verdict is its verdict at each of the forms' degrees
    for (const long n : form_degrees)
      degrees.push_back({n, own.verdict, own.strength, own.backend, own.seconds, "",
                         own.strength == Strength::exact_instances ? own.decided : 0,
                         own.certificate ? own.certificate->recheck : ""});
  bool changed = false, argued = false;
  for (const FormProof& p : proofs) {
    const auto d = std::find_if(degrees.begin(), degrees.end(), [&](const DegreeVerdict& x) { return x.n == p.n; });
    // A refutation stands (a form holds in its own box; a counterexample may lie outside),
    // and so does stronger evidence, or as strong of the claim's own (a proof, an argument).
    if (d == degrees.end() || d->verdict == Outcome::refuted) continue;
    const int have = badness(d->verdict, d->strength), give = badness(Outcome::confirmed, p.strength);
    if (have > give || (have == give && d->via.empty())) continue;
    *d = DegreeVerdict{p.n, Outcome::confirmed, p.strength, p.strength == Strength::proved ? p.backend : "", p.seconds, p.via, 0, ""};
    changed = true;
    argued = argued || p.strength == Strength::argued;
  }
  if (!changed) return own;
  own.degrees = degrees;
  const std::string summary = degree_summary(own);
  if (own.verdict == Outcome::refuted) {
    own.reason += "; by degree: " + summary;
    return own;
  }
  const auto worst = *std::min_element(degrees.begin(), degrees.end(), [](const DegreeVerdict& a, const DegreeVerdict& b) {
    return badness(a.verdict, a.strength) < badness(b.verdict, b.strength);
  });
  own.verdict = worst.verdict;
  own.strength = worst.strength;
  if (own.strength == Strength::proved) {
    own.backend = worst.backend;
    own.seconds = worst.seconds;
  }
  own.reason = summary + "; each form's proof holds in the form's own parameter box (its reading says which), or beyond it where "
               "the form is scale-normalised (its part's reason says so); " +
               (argued ? "a degree argued via an every-n form has every lemma of that form, and of the claims it uses, proved and the argument that joins "
                         "them for every degree in words (the form's reading, and the claim's where it applies the form); "
                       : "") +
               "the claim's own evidence: " + own.reason;
  return own;
}

Verdict with_uses(const FileClaim& f, Verdict v, const std::function<const Verdict*(const std::string&)>& judged,
                  const ProofStore* store) {
  if (f.uses.empty() || v.interrupted) return v;
  v.uses.clear();
  std::string said;
  for (const auto& id : f.uses) {
    Use u{id, false, ""};
    if (const Verdict* w = judged(id)) {
      u.proved = w->verdict == Outcome::confirmed && w->strength == Strength::proved;
      u.by = "this run";
    } else if (store) {
      FormProof ignored;
      u.proved = proves_all(used_claim(f, id), *store, ignored);
      u.by = store->shown() + (ignored.certified > 0 ? " and the certificates that need no solver" : "");
    }
    said += (said.empty() ? "" : ", ") + id + " (" + use_status(u) + ")";
    v.uses.push_back(std::move(u));
  }
  v.reason += "; it rests on " + said + ", which it cites (uses) and the provers did not assume";
  return v;
}

Verdict with_stored_proof(const FileClaim::Part& part, Verdict v, const ProofStore& store) {
  return with_stored(part, std::move(v), store, store.lookup(part));
}

Verdict with_stored(const FileClaim::Part& part, Verdict v, const ProofStore& store, const ProofStore::Found& found) {
  if (v.interrupted) return v;
  switch (found.status) {
    case ProofStore::Found::Status::none: return v;
    case ProofStore::Found::Status::stale:
    case ProofStore::Found::Status::broken: v.reason += "; " + found.note + " (not used)"; return v;
    case ProofStore::Found::Status::undecided:
      v.reason += "; z3 did not decide it in either encoding within " +
                  (found.effort > 0 ? "rlimit " + std::to_string(found.effort)
                                    : std::to_string(static_cast<long>(found.seconds)) + " s") +
                  " (the proof store, on the part's input now): not asked again at that effort or less";
      return v;
    case ProofStore::Found::Status::proved: break;
  }
  const StoredProof& p = *found.proof;
  const std::string what = part.claim.id + (part.label.empty() ? "" : " (" + part.label + ")");
  if (v.verdict == Outcome::refuted)
    throw InternalError("the stored proof " + store.path_of(p) + " of " + what + " is contradicted by a certified counterexample (" +
                        v.certificate->recheck + ")");
  const std::string sampled = v.reason;
  v.verdict = Outcome::confirmed;
  v.strength = Strength::proved;
  v.backend = p.backend;
  v.encoding = p.encoding;
  v.seconds = p.seconds;
  v.agreed = p.agreed;
  v.confirmation = p.agreed.empty() ? "" : "re-checked by " + joined(p.agreed);
  v.stored = StoredRef{store.path_of(p), p.digest, store.rerun(p)};
  v.normalised = normalised_form(part);
  v.reason = p.backend + " proved it: " + negation_proved(part) + " in the " + p.encoding + " encoding; a stored proof, whose input " + store.path_of(p) +
             " has the digest of the part's input now (rerun without stabgeom: " + v.stored->rerun + ")" +
             (v.confirmation.empty() ? "" : "; " + v.confirmation) + "; the sampling cross-checked it: " + sampled;
  return v;
}

}  // namespace stabgeom::proofs
