#include "reports/claim_json.hpp"

namespace stabgeom::reports {

using nlohmann::ordered_json;

ordered_json claim_json(const proofs::Claim& c) {
  auto params = ordered_json::array();
  for (const auto& p : c.parameters) {
    ordered_json j{{"name", p.name}, {"lo", to_string(p.lo)}, {"hi", to_string(p.hi)}};
    if (p.integer) j["integer"] = true;
    params.push_back(j);
  }
  ordered_json j{{"id", c.id},          {"source", c.source},   {"statement", c.statement},
                 {"reading", c.reading}, {"parameters", params}, {"normalisation", c.normalisation}};
  if (!c.file.empty()) j["file"] = c.file;
  if (!c.formula.empty()) j["formula"] = c.formula;
  if (c.proof) j["proof"] = *c.proof;
  if (c.corrected_by) j["corrected_by"] = *c.corrected_by;
  if (c.fails_where) j["fails_where"] = *c.fails_where;
  return j;
}

ordered_json evaluation_json(const proofs::Claim& c, const proofs::Point& p, const proofs::Evaluation& e) {
  ordered_json params;
  for (std::size_t i = 0; i < c.parameters.size(); ++i) params[c.parameters[i].name] = to_string(p[i]);
  auto witnesses = ordered_json::array();
  for (const auto& w : e.witnesses) witnesses.push_back({{"what", w.what}, {"value", w.value}, {"recheck", w.recheck}});
  auto formulas = ordered_json::array();
  for (const auto& f : e.formulas)
    formulas.push_back({{"name", f.name}, {"printed", f.printed}, {"computed", f.computed}, {"equal", f.equal}});
  ordered_json j{{"params", params},
                 {"hypothesis", std::string(proofs::to_string(e.hypothesis))},
                 {"conclusion", std::string(proofs::to_string(e.conclusion))},
                 {"violated", e.violated()},
                 {"detail", e.detail},
                 {"witnesses", witnesses}};
  if (!formulas.empty()) j["formulas"] = formulas;
  return j;
}

ordered_json verdict_json(const proofs::Claim& c, const proofs::Verdict& v) {
  ordered_json j{{"id", v.id}, {"source", c.source}, {"statement", c.statement}, {"verdict", proofs::to_string(v.verdict)}};
  if (v.strength != proofs::Strength::none) j["strength"] = proofs::to_string(v.strength);
  j["reason"] = v.reason;
  if (v.certificate) {
    j["certificate"] = evaluation_json(c, v.certificate->point, v.certificate->evaluation);
    j["certificate"]["recheck"] = v.certificate->recheck;
  }
  if (v.strength == proofs::Strength::exact_instances) j["instances"] = v.decided;
  j["points_drawn"] = v.instances;
  j["hypothesis_held"] = v.hypothesis_held;
  j["decided"] = v.decided;
  j["method"] = v.method;
  if (v.evaluations > 0) j["evaluations"] = v.evaluations;
  if (v.evaluations_to_certificate >= 0) j["evaluations_to_certificate"] = v.evaluations_to_certificate;
  if (v.worst_case) {
    j["worst_case"] = evaluation_json(c, v.worst_case->point, v.worst_case->evaluation);
    j["worst_case"]["recheck"] = v.worst_case->recheck;
    j["worst_case"]["margin"] = v.worst_margin;
  }
  if (v.interrupted) j["interrupted"] = true;
  if (!v.backend.empty()) j["backend"] = v.backend;
  if (!v.encoding.empty()) j["encoding"] = v.encoding;
  if (!v.backend.empty()) j["seconds"] = v.seconds;
  if (!v.confirmation.empty()) j["confirmation"] = v.confirmation;
  if (!v.backend.empty()) j["agreed_by"] = v.agreed;
  if (v.found && v.certificate && v.found->point.values != v.certificate->point.values) {
    j["found"] = evaluation_json(c, v.found->point, v.found->evaluation);
    j["found"]["recheck"] = v.found->recheck;
  }
  j["seed"] = v.seed;
  j["budget"] = v.budget;
  if (c.corrected_by) j["corrected_by"] = *c.corrected_by;
  if (c.fails_where && v.verdict == proofs::Outcome::refuted) j["fails_where"] = *c.fails_where;
  if (!v.parts.empty()) {
    // Every part (a degree family's instance, an iff's direction); and per degree, the worst
    // of its parts, for a family of one integer parameter.
    auto parts = ordered_json::array();
    for (const auto& p : v.parts) {
      ordered_json x{{"label", p.label}};
      for (const auto& [name, value] : p.families) x[name] = value;
      if (!p.direction.empty()) x["direction"] = p.direction;
      x["verdict"] = proofs::to_string(p.verdict);
      if (p.strength != proofs::Strength::none) x["strength"] = proofs::to_string(p.strength);
      x["reason"] = p.reason;
      if (!p.recheck.empty()) x["recheck"] = p.recheck;
      if (!p.backend.empty()) x["backend"] = p.backend, x["seconds"] = p.seconds, x["agreed_by"] = p.agreed;
      if (!p.encoding.empty()) x["encoding"] = p.encoding;
      parts.push_back(x);
    }
    auto degrees = ordered_json::array();
    for (const auto& d : proofs::degrees_of(v)) {
      ordered_json x{{"n", d.n}, {"verdict", proofs::to_string(d.verdict)}};
      if (d.strength != proofs::Strength::none) x["strength"] = proofs::to_string(d.strength);
      if (!d.backend.empty()) x["backend"] = d.backend, x["seconds"] = d.seconds;
      degrees.push_back(x);
    }
    j["parts"] = parts;
    if (!degrees.empty()) j["degrees"] = degrees, j["degree_summary"] = proofs::degree_summary(v);
  }
  return j;
}

}  // namespace stabgeom::reports
