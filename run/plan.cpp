#include "run/plan.hpp"

#include <numeric>

#include "geom/error.hpp"
#include "proofs/forms.hpp"
#include "reports/text.hpp"
#include "run/cluster.hpp"

namespace stabgeom::run {
namespace {

// What a unit keeps beside the JSON and the text, to rebuild the report: the worst part's
// label, the representative point, the claim's time.
Json report_data(const Item& item, const proofs::Claim& worst, const proofs::Verdict& v, double seconds) {
  Json r{{"seconds", seconds}};
  if (item.file)
    for (const auto& inst : item.file->instances)
      for (const auto& part : inst.parts)
        if (&part.claim == &worst) r["part"] = part.label;
  if (v.representative) r["representative"] = proofs::format_point(worst, *v.representative);
  return r;
}

std::vector<std::uint64_t> every(std::size_t n) {
  std::vector<std::uint64_t> all(n);
  std::iota(all.begin(), all.end(), std::uint64_t{0});
  return all;
}

}  // namespace

Json unit_result(const Item& target, const proofs::Claim& c, const proofs::Verdict& v, double seconds) {
  return Json{{"json", proofs::to_json(c, v)},
              {"text", reports::verdict_text(c, v)},
              {"report", report_data(target, c, v, seconds)},
              {"interrupted", v.interrupted}};
}

Rebuilt rebuild(const Item& item, const Json& j, const Json& data) {
  Rebuilt r;
  r.claim = item.claim;
  if (item.file) {
    r.claim = nullptr;
    const std::string label = data.value("part", std::string());
    for (const auto& inst : item.file->instances)
      for (const auto& part : inst.parts)
        if (part.label == label && !r.claim) r.claim = &part.claim;
    if (!r.claim) throw proofs::MalformedJson("no part labelled \"" + label + "\"");
  }
  r.verdict = proofs::verdict_from_json(*r.claim, j, item.file);
  if (data.contains("representative"))
    r.verdict.representative = proofs::parse_point(*r.claim, data["representative"].get<std::string>(), "the stored verdict");
  r.seconds = data.value("seconds", 0.0);
  return r;
}

Rebuilt received(const Item& item, const Json& unit) {
  try {
    Rebuilt r = rebuild(item, unit.at("json"), unit.at("report"));
    STABGEOM_CHECK(proofs::to_json(*r.claim, r.verdict) == unit["json"] &&
                       reports::verdict_text(*r.claim, r.verdict) == unit.at("text"),
                   "the verdict of " + item.claim->id + " does not rebuild from its unit's result");
    return r;
  } catch (const proofs::MalformedJson& x) {
    throw InternalError("the unit result of " + item.claim->id + " is malformed: " + x.what());
  } catch (const nlohmann::json::exception& x) {
    throw InternalError("the unit result of " + item.claim->id + " is malformed: " + x.what());
  } catch (const Error& x) {
    throw InternalError("the unit result of " + item.claim->id + " holds a point that is not the claim's: " + x.what());
  }
}

Plan::Plan(const std::vector<Item>& items) : Plan(items, every(items.size())) {}

Plan::Plan(const std::vector<Item>& items, const std::vector<std::uint64_t>& which, const proofs::ProofStore* store)
    : items_(items), store_(store) {
  for (const auto k : which) {
    const Item& item = items[k];
    auto& mine = of_item_[k];
    if (item.file)
      for (const auto& inst : item.file->instances)
        for (const auto& part : inst.parts) mine.push_back(units_.size()), units_.push_back({k, &part});
    else
      mine.push_back(units_.size()), units_.push_back({k, nullptr});
  }
  results_.resize(units_.size());
}

std::vector<double> Plan::costs() const {
  std::vector<double> c;
  for (const Unit& u : units_) c.push_back(static_cast<double>(1 + claim_of(u).parameters.size()));
  return c;
}

std::optional<std::size_t> Plan::finished(std::size_t u, const Json& result) {
  results_[u] = result;
  for (const auto k : of_item_.at(units_[u].item))
    if (results_[k].is_null()) return std::nullopt;
  return units_[u].item;
}

bool Plan::failed(std::size_t k) const {
  for (const auto u : of_item_.at(k))
    if (!results_[u].contains("ok")) return true;
  return false;
}

const Rebuilt& Plan::combined(std::size_t k) {
  if (const auto it = combined_.find(k); it != combined_.end()) return it->second;
  const Item& item = items_[k];
  const auto& mine = of_item_.at(k);
  Rebuilt r;
  if (!item.file) {
    r = received(item, cluster::raise(results_[mine.front()]));
  } else {
    std::map<const proofs::FileClaim::Part*, Rebuilt> parts;
    for (const auto u : mine) {
      parts.emplace(units_[u].part, received(target_of(units_[u]), cluster::raise(results_[u])));
      r.seconds += parts.at(units_[u].part).seconds;
    }
    r.verdict = proofs::judge_file_parts(
        *item.file, [&](const proofs::FileClaim::Part& p) { return parts.at(&p).verdict; }, r.claim);
  }
  if (store_) r.verdict = proofs::with_forms(*item.claim, std::move(r.verdict), *store_);
  return combined_.emplace(k, std::move(r)).first->second;
}

Json Plan::entry(std::size_t k) {
  const Rebuilt& r = combined(k);
  return unit_result(items_[k], *r.claim, r.verdict, r.seconds);
}

std::vector<std::pair<std::string, std::string>> Plan::files(std::size_t k) const {
  std::vector<std::pair<std::string, std::string>> f;
  for (const auto u : of_item_.at(k))
    if (results_[u].contains("ok") && results_[u]["ok"].contains("files"))
      for (const auto& x : results_[u]["ok"]["files"]) f.push_back({x[0].get<std::string>(), x[1].get<std::string>()});
  return f;
}

std::vector<proofs::StoredProof> Plan::stored(std::size_t k) const {
  std::vector<proofs::StoredProof> out;
  for (const auto u : of_item_.at(k))
    if (results_[u].contains("ok") && results_[u]["ok"].contains("stored"))
      for (const auto& x : results_[u]["ok"]["stored"]) out.push_back(proofs::stored_proof_from_json(x));
  return out;
}

std::vector<reports::RunRecord::Unit> Plan::unit_times() const {
  std::vector<reports::RunRecord::Unit> t;
  for (std::size_t u = 0; u < units_.size(); ++u)
    if (results_[u].contains("ok"))
      t.push_back({items_[units_[u].item].claim->id, units_[u].part ? units_[u].part->label : "",
                   results_[u]["ok"]["report"].value("seconds", 0.0)});
  return t;
}

void Plan::take(std::vector<Json> results) {
  for (std::size_t u = 0; u < results.size(); ++u)
    if (results_[u].is_null()) results_[u] = std::move(results[u]);
}

}  // namespace stabgeom::run
