// One verdict per claim and degree: the strongest evidence there is. A claim's own verdict
// (its parts', or its sampled degrees) is merged with what its fixed-degree forms
// (Claim::forms) have proved, by the proof store, at each degree: a proof there beats
// exact instances and an argument in words; a refutation stands. The claim's strength is
// then the weakest over the degrees it covers, and its reason says which degrees are
// proved through which form.
#pragma once

#include "proofs/claim.hpp"
#include "proofs/proof_store.hpp"
#include "proofs/verify.hpp"

namespace stabgeom::proofs {

// The verdict of `claim` with its forms' stored proofs merged in, degree by degree.
// Unchanged for a claim without forms.
Verdict with_forms(const Claim& claim, Verdict own, const ProofStore& store);

// A part's sampled verdict with the store's proof of it, if the store holds one whose
// digest matches: confirmed (proved), naming the stored input and the command that reruns
// it, the sampling kept as the cross-check. A stale or broken entry is said, not used. A
// certified counterexample against a stored proof is an InternalError.
Verdict with_stored_proof(const FileClaim::Part& part, Verdict sampled, const ProofStore& store);
// The same with the part's lookup already made; an undecided entry is said.
Verdict with_stored(const FileClaim::Part& part, Verdict sampled, const ProofStore& store, const ProofStore::Found& found);

}  // namespace stabgeom::proofs
