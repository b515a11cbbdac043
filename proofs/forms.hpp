// One verdict per claim and degree: the strongest evidence there is. A claim's own verdict
// (its parts', or its sampled degrees) is merged with what its fixed-degree forms
// (Claim::forms) have proved, by the proof store or by a certificate that needs no solver
// (hermite.hpp: solver_free_certificate, redone here), at each degree: a proof there beats
// exact instances and an argument in words; a refutation stands. The claim's strength is
// then the weakest over the degrees it covers, and its reason says which degrees are
// proved through which form.
#pragma once

#include <functional>
#include <string>

#include "proofs/claim.hpp"
#include "proofs/proof_store.hpp"
#include "proofs/verify.hpp"

namespace stabgeom::proofs {

// The verdict of `claim` with its forms' stored proofs merged in, degree by degree.
// Unchanged for a claim without forms.
Verdict with_forms(const Claim& claim, Verdict own, const ProofStore& store);

// Whether the store (or a certificate that needs no solver) proves every part of every claim
// that `f` uses (FileClaim::uses), and of every claim those use. True for a claim without uses.
bool uses_proved(const FileClaim& f, const ProofStore& store);

// The verdict of a claim with uses = [...], with Verdict::uses set and its reason extended:
// each used claim's proof as this run's verdict of it gives it (`judged`: the verdict of an id
// that this run judged, or null), else as `store` (may be null) gives it. The verdict itself
// is unchanged: it is what the claim's own parts show; the used claims are its cited lemmas.
Verdict with_uses(const FileClaim& f, Verdict v, const std::function<const Verdict*(const std::string&)>& judged,
                  const ProofStore* store);

// A part's sampled verdict with the store's proof of it, if the store holds one whose
// digest matches: confirmed (proved), naming the stored input and the command that reruns
// it, the sampling kept as the cross-check. A stale or broken entry is said, not used. A
// certified counterexample against a stored proof is an InternalError.
Verdict with_stored_proof(const FileClaim::Part& part, Verdict sampled, const ProofStore& store);
// The same with the part's lookup already made; an undecided entry is said.
Verdict with_stored(const FileClaim::Part& part, Verdict sampled, const ProofStore& store, const ProofStore::Found& found);

}  // namespace stabgeom::proofs
