// The proof store: the proofs that `stabgeom prove --out DIR` found, each keyed by the
// SHA-256 digest of the solver input it decided, as DIR/store.json beside the inputs
// themselves (DIR/claims/...). The committed proofs report, reports/generated/proofs, is
// the catalogue's store (tools/prove_catalogue.sh writes it).
//
// verify reads it: a part whose solver input, produced by the claim as it is now, has the
// digest of a stored proof is proved, and its verdict says where the proof came from and
// how to rerun it without stabgeom (`z3 FILE`, `qepcad +N... < FILE`). An entry whose
// digest no longer matches is stale and not used; an entry that is malformed, or whose
// file is missing, is a problem reported by name and never counted as a proof. The
// solvers' answers are trusted as they stand in the store: CI reruns every stored proof
// with the plain z3 and qepcad, and checks that every digest matches.
#pragma once

#include <string>
#include <vector>

#include "proofs/claim_file.hpp"
#include "proofs/verdict_json.hpp"

namespace stabgeom::proofs {

struct StoredProof {
  std::string claim, part;  // the claim's id, the part's label ("" for a claim of one part)
  // "unsat": a proof. "unknown": z3 had no answer on this input within the resource limit
  // `rlimit` (spent), or within `timeout` seconds (a wall-clock cap that ended it first);
  // verify then need not ask again at that effort or less.
  std::string answer = "unsat";
  long rlimit = 0;
  double timeout = 0;
  std::string format;       // "smt2" (z3) or "qepcad" (QEPCAD B)
  std::string encoding;     // "lienard-chipart" or "routh"
  std::string backend;      // "z3 4.8.12", "qepcad B 1.74"
  std::string digest;       // sha256_digest of the solver input
  std::string file;         // the input as written in the store: claims/ID[.part].ENCODING.smt2
  long qepcad_cells = 0;    // QEPCAD B's +N
  double seconds = 0;       // the solver's time when it proved it
  std::vector<std::string> agreed;  // the back-ends that re-checked it
};

Json to_json(const StoredProof& p);
// Throws MalformedJson or nlohmann's exceptions.
StoredProof stored_proof_from_json(const Json& j);

// The solver input of a part in a store's format and encoding: z3's SMT-LIB text
// (solve::smt2_input) or QEPCAD B's (solve::qepcad_input); empty, with `why`, where none.
std::string solver_input(const FileClaim::Part& part, const std::string& format, const std::string& encoding, std::string& why);

class ProofStore {
 public:
  ProofStore() = default;  // no proofs

  // Reads DIR/store.json; `shown` is how commands name DIR (the committed store:
  // "reports/generated/proofs", relative to the checkout). A DIR without store.json, or an
  // index that is not a store, is an Error (bad-store) naming `option`; a bad entry is a
  // problem, not an error.
  static ProofStore load(const std::string& dir, const std::string& shown, const std::string& option);

  struct Found {
    // proved: a stored proof of the part's input now; undecided: every z3 encoding spent at
    // least the asked effort on it without an answer (the least of them is `effort`).
    enum class Status { none, proved, undecided, stale, broken };
    Status status = Status::none;
    const StoredProof* proof = nullptr;
    std::string note;  // why stale or broken
    long effort = 0;      // undecided: the least rlimit spent (0: cut by a wall-clock cap)
    double seconds = 0;   // undecided: the least wall-clock cap that ended an attempt
  };
  // The part's stored proof, if any entry of its claim and label has the digest of the
  // input the part produces now; else whether both z3 encodings are stored undecided.
  Found lookup(const FileClaim::Part& part) const;

  // Where a stored proof's input is, as commands name it, and the command that reruns it.
  std::string path_of(const StoredProof& p) const { return shown_ + "/" + p.file; }
  // How commands name the store's directory ("reports/generated/proofs").
  const std::string& shown() const { return shown_; }
  std::string rerun(const StoredProof& p) const;

  const std::vector<StoredProof>& proofs() const { return proofs_; }
  const std::vector<std::string>& problems() const { return problems_; }
  bool empty() const { return proofs_.empty(); }

 private:
  std::string shown_;
  std::vector<StoredProof> proofs_;
  std::vector<std::string> problems_;  // by name: "nik23.stodola (n = 3): the file ... is missing"
};

// The store.json of `prove --out`: every proved part's entry, in part order.
std::string store_index(const std::vector<StoredProof>& proofs);

}  // namespace stabgeom::proofs
