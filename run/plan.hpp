// The plan of a run: what it judges (items), cut into plan units (a claim, or one part of
// a claim judged in parts: a degree of a family, a direction of an iff), and how each
// unit's verdict comes back as an object (Rebuilt) from what the unit sent. Rank 0
// combines a claim's verdict from its parts' exactly as a plain run does
// (judge_file_parts), from the rebuilt verdicts, so the output is the same for any number
// of ranks; a checkpoint entry is rebuilt the same way (run/checkpoint.hpp).
#pragma once

#include <cstddef>
#include <map>
#include <optional>
#include <utility>
#include <vector>

#include "proofs/claim.hpp"
#include "proofs/claim_file.hpp"
#include "proofs/proof_store.hpp"
#include "proofs/verdict_json.hpp"
#include "proofs/verify.hpp"
#include "reports/report.hpp"

namespace stabgeom::run {

using proofs::Json;

// What a run judges: a claim, and the file (or data claim) whose parts it has (or null).
struct Item {
  const proofs::Claim* claim;
  const proofs::FileClaim* file;
};

// A verdict as a run holds it: what verify would have printed, for the text, the JSON and
// the report.
struct Rebuilt {
  const proofs::Claim* claim = nullptr;  // for a claim judged in parts: its worst part's
  proofs::Verdict verdict;
  double seconds = 0;
};

// What a unit sends back: the verdict of `c` (a whole claim, or one part of a claim judged
// in parts) as JSON, text and report data (the worst part's label, the representative
// point, the time); `target` is what rebuilds it.
Json unit_result(const Item& target, const proofs::Claim& c, const proofs::Verdict& v, double seconds);

// The verdict from a unit's JSON and report data, its points re-evaluated exactly (the
// codec's verdict_from_json). Throws MalformedJson, nlohmann's exceptions or Error.
Rebuilt rebuild(const Item& item, const Json& json, const Json& data);

// A unit's verdict rebuilt on rank 0 from what the unit sent. The unit is our own
// computation, so a verdict that does not survive, or does not print as the unit printed
// it, is an InternalError.
Rebuilt received(const Item& item, const Json& unit);

class Plan {
 public:
  struct Unit {
    std::size_t item;
    const proofs::FileClaim::Part* part;  // null: the whole claim
  };

  // The units of the claims which[0], which[1], ... of `items` (all of them without `which`).
  // With `store`, each claim's combined verdict takes its fixed-degree forms' stored proofs
  // (proofs::with_forms).
  explicit Plan(const std::vector<Item>& items);
  Plan(const std::vector<Item>& items, const std::vector<std::uint64_t>& which, const proofs::ProofStore* store = nullptr);

  const std::vector<Unit>& units() const { return units_; }
  const std::vector<Item>& items() const { return items_; }

  // Expected cost, for the order in which ranks take units (longest first): the number of
  // parameters searched, plus one.
  std::vector<double> costs() const;

  const proofs::Claim& claim_of(const Unit& u) const { return u.part ? u.part->claim : *items_[u.item].claim; }
  // What rebuilds a unit's verdict: its part alone, or the claim.
  Item target_of(const Unit& u) const { return u.part ? Item{&u.part->claim, nullptr} : items_[u.item]; }

  // Rank 0: unit u finished. Returns its claim's index once every unit of the claim has.
  std::optional<std::size_t> finished(std::size_t u, const Json& result);
  // Did a unit of claim k fail (an error, raised by combined())?
  bool failed(std::size_t k) const;
  // Claim k's verdict, combined from its units (once all are finished).
  const Rebuilt& combined(std::size_t k);
  // Claim k's JSON, text and report data, as a checkpoint entry stores them.
  Json entry(std::size_t k);
  // The files its units sent (the solver inputs of prove --out), in part order.
  std::vector<std::pair<std::string, std::string>> files(std::size_t k) const;
  // The proof-store entries its units sent (prove), in part order.
  std::vector<proofs::StoredProof> stored(std::size_t k) const;
  // The wall time of every unit that ran, for run.json.
  std::vector<reports::RunRecord::Unit> unit_times() const;
  // Rank 0, after the run: every unit's result, where finished() has not stored it.
  void take(std::vector<Json> results);

 private:
  const std::vector<Item>& items_;
  const proofs::ProofStore* store_ = nullptr;
  std::vector<Unit> units_;
  std::map<std::size_t, std::vector<std::size_t>> of_item_;
  std::vector<Json> results_;
  std::map<std::size_t, Rebuilt> combined_;
};

}  // namespace stabgeom::run
