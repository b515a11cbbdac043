#include "proofs/verdict_json.hpp"

#include "geom/error.hpp"
#include "proofs/enum_names.hpp"

namespace stabgeom::proofs {

using ordered_json = Json;

ordered_json claim_json(const Claim& c) {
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

ordered_json evaluation_json(const Claim& c, const Point& p, const Evaluation& e) {
  ordered_json params;
  for (std::size_t i = 0; i < c.parameters.size(); ++i) params[c.parameters[i].name] = to_string(p[i]);
  auto witnesses = ordered_json::array();
  for (const auto& w : e.witnesses) witnesses.push_back({{"what", w.what}, {"value", w.value}, {"recheck", w.recheck}});
  auto formulas = ordered_json::array();
  for (const auto& f : e.formulas)
    formulas.push_back({{"name", f.name}, {"printed", f.printed}, {"computed", f.computed}, {"equal", f.equal}});
  ordered_json j{{"params", params},
                 {"hypothesis", std::string(to_string(e.hypothesis))},
                 {"conclusion", std::string(to_string(e.conclusion))},
                 {"violated", e.violated()},
                 {"detail", e.detail},
                 {"witnesses", witnesses}};
  if (!formulas.empty()) j["formulas"] = formulas;
  return j;
}

namespace {

ordered_json to_json(const StoredRef& r) { return {{"file", r.file}, {"digest", r.digest}, {"rerun", r.rerun}}; }

StoredRef stored_ref_of(const ordered_json& j) {
  return {j.at("file").get<std::string>(), j.at("digest").get<std::string>(), j.at("rerun").get<std::string>()};
}

}  // namespace

ordered_json to_json(const Claim& c, const Verdict& v) {
  ordered_json j{{"id", v.id}, {"source", c.source}, {"statement", c.statement}, {"verdict", to_string(v.verdict)}};
  if (v.strength != Strength::none) j["strength"] = to_string(v.strength);
  j["reason"] = v.reason;
  if (v.certificate) {
    j["certificate"] = evaluation_json(c, v.certificate->point, v.certificate->evaluation);
    j["certificate"]["recheck"] = v.certificate->recheck;
  }
  if (v.strength == Strength::exact_instances) j["instances"] = v.decided;
  j["points_drawn"] = v.instances;
  j["hypothesis_held"] = v.hypothesis_held;
  j["decided"] = v.decided;
  j["method"] = method_label(v);
  if (v.evaluations > 0) j["evaluations"] = v.evaluations;
  if (v.evaluations_to_certificate >= 0) j["evaluations_to_certificate"] = v.evaluations_to_certificate;
  if (v.worst_case) {
    j["worst_case"] = evaluation_json(c, v.worst_case->point, v.worst_case->evaluation);
    j["worst_case"]["recheck"] = v.worst_case->recheck;
    j["worst_case"]["margin"] = v.worst_margin;
  }
  if (v.interrupted) j["interrupted"] = true;
  if (!v.resumed_from.empty()) j["resumed_from"] = v.resumed_from;
  if (!v.normalised.empty()) j["normalised"] = v.normalised;
  if (!v.by_symmetry.empty()) j["by_symmetry"] = v.by_symmetry;
  if (!v.positivity.empty()) j["positivity"] = v.positivity;
  if (!v.hermite.empty()) j["hermite"] = v.hermite;
  if (!v.uses.empty()) {
    auto u = Json::array();
    for (const Use& x : v.uses) u.push_back({{"claim", x.claim}, {"proved", x.proved}, {"by", x.by}});
    j["uses"] = std::move(u);
  }
  if (!v.backend.empty()) j["backend"] = v.backend;
  if (!v.encoding.empty()) j["encoding"] = v.encoding;
  if (!v.backend.empty()) j["seconds"] = v.seconds;
  if (v.effort > 0) j["rlimit"] = v.effort;
  if (!v.confirmation.empty()) j["confirmation"] = v.confirmation;
  if (!v.backend.empty()) j["agreed_by"] = v.agreed;
  if (v.found && v.certificate && v.found->point.values != v.certificate->point.values) {
    j["found"] = evaluation_json(c, v.found->point, v.found->evaluation);
    j["found"]["recheck"] = v.found->recheck;
  }
  j["seed"] = v.seed;
  j["budget"] = v.budget;
  if (c.corrected_by) j["corrected_by"] = *c.corrected_by;
  if (c.fails_where && v.verdict == Outcome::refuted) j["fails_where"] = *c.fails_where;
  if (v.stored) j["stored_proof"] = to_json(*v.stored);
  if (!v.parts.empty()) {
    // Every part (a degree family's instance, an iff's direction).
    auto parts = ordered_json::array();
    for (const auto& p : v.parts) {
      ordered_json x{{"label", p.label}};
      for (const auto& [name, value] : p.families) x[name] = value;
      if (!p.direction.empty()) x["direction"] = p.direction;
      x["verdict"] = to_string(p.verdict);
      if (p.strength != Strength::none) x["strength"] = to_string(p.strength);
      x["reason"] = p.reason;
      if (!p.recheck.empty()) x["recheck"] = p.recheck;
      if (p.strength == Strength::exact_instances) x["instances"] = p.instances;
      if (!p.backend.empty()) x["backend"] = p.backend, x["seconds"] = p.seconds, x["agreed_by"] = p.agreed;
      if (!p.encoding.empty()) x["encoding"] = p.encoding;
      if (p.effort > 0) x["rlimit"] = p.effort;
      if (p.stored) x["stored_proof"] = to_json(*p.stored);
      if (!p.normalised.empty()) x["normalised"] = p.normalised;
      if (!p.by_symmetry.empty()) x["by_symmetry"] = p.by_symmetry;
      if (!p.positivity.empty()) x["positivity"] = p.positivity;
      if (!p.hermite.empty()) x["hermite"] = p.hermite;
      parts.push_back(x);
    }
    j["parts"] = parts;
  }
  // Per degree, the strongest evidence there is (a family's parts, a degree parameter's
  // sampled counts, the proofs of fixed-degree forms).
  auto degrees = ordered_json::array();
  for (const auto& d : degrees_of(v)) {
    ordered_json x{{"n", d.n}, {"verdict", to_string(d.verdict)}};
    if (d.strength != Strength::none) x["strength"] = to_string(d.strength);
    if (!d.backend.empty()) x["backend"] = d.backend, x["seconds"] = d.seconds;
    if (!d.via.empty()) x["via"] = d.via;
    if (d.instances > 0) x["instances"] = d.instances;
    if (!d.recheck.empty()) x["recheck"] = d.recheck;
    degrees.push_back(x);
  }
  if (!degrees.empty()) j["degrees"] = degrees, j["degree_summary"] = degree_summary(v);
  return j;
}


namespace {

// A name read back through its table, or MalformedJson naming what it should have been.
template <typename E>
E named(const std::optional<E>& found, const std::string& what, const std::string& name) {
  if (!found) throw MalformedJson("no such " + what + " \"" + name + "\"");
  return *found;
}

// "random (no margin)" is the random method with the flag.
std::pair<Method, bool> method_of(const std::string& label) {
  constexpr std::string_view suffix = " (no margin)";
  const bool no_margin = label.size() > suffix.size() && label.compare(label.size() - suffix.size(), suffix.size(), suffix) == 0;
  const std::string name = no_margin ? label.substr(0, label.size() - suffix.size()) : label;
  return {named(method_named(name), "method", label), no_margin};
}

}  // namespace

Verdict verdict_from_json(const Claim& c, const ordered_json& j, const FileClaim* file) {
  Verdict v;
  auto point = [&](const ordered_json& params) {
    std::string text;
    for (const auto& [name, value] : params.items()) text += (text.empty() ? "" : ",") + name + "=" + value.get<std::string>();
    return parse_point(c, text, "the stored verdict");
  };
  v.id = j.at("id").get<std::string>();
  const std::string verdict = j.at("verdict").get<std::string>(), strength = j.value("strength", std::string());
  v.verdict = named(outcome_named(verdict), "verdict", verdict);
  v.strength = named(strength_named(strength), "strength", strength);
  v.reason = j.at("reason").get<std::string>();
  if (j.contains("certificate")) v.certificate = certificate_at(c, point(j["certificate"].at("params")));
  if (j.contains("found")) v.found = certificate_at(c, point(j["found"].at("params")));
  else if (v.certificate) v.found = v.certificate;
  v.instances = j.at("points_drawn").get<long>();
  v.hypothesis_held = j.at("hypothesis_held").get<long>();
  v.decided = j.at("decided").get<long>();
  std::tie(v.method, v.no_margin) = method_of(j.at("method").get<std::string>());
  v.evaluations = j.value("evaluations", 0L);
  v.evaluations_to_certificate = j.value("evaluations_to_certificate", -1L);
  if (j.contains("worst_case")) {
    v.worst_case = certificate_at(c, point(j["worst_case"].at("params")));
    v.worst_margin = j["worst_case"].at("margin").get<double>();
  }
  v.interrupted = j.value("interrupted", false);
  v.resumed_from = j.value("resumed_from", std::string());
  v.normalised = j.value("normalised", std::string());
  v.by_symmetry = j.value("by_symmetry", std::string());
  v.positivity = j.value("positivity", std::string());
  v.hermite = j.value("hermite", std::string());
  if (j.contains("uses"))
    for (const auto& x : j["uses"]) v.uses.push_back({x.at("claim").get<std::string>(), x.at("proved").get<bool>(), x.at("by").get<std::string>()});
  v.backend = j.value("backend", std::string());
  v.encoding = j.value("encoding", std::string());
  v.seconds = j.value("seconds", 0.0);
  v.effort = j.value("rlimit", 0L);
  v.confirmation = j.value("confirmation", std::string());
  if (j.contains("agreed_by")) v.agreed = j["agreed_by"].get<std::vector<std::string>>();
  v.seed = j.at("seed").get<std::uint64_t>();
  v.budget = j.at("budget").get<long>();
  if (j.contains("stored_proof")) v.stored = stored_ref_of(j["stored_proof"]);
  if (j.contains("degrees"))
    for (const auto& x : j["degrees"]) {
      DegreeVerdict d;
      d.n = x.at("n").get<long>();
      const std::string dv = x.at("verdict").get<std::string>(), ds = x.value("strength", std::string());
      d.verdict = named(outcome_named(dv), "verdict", dv);
      d.strength = named(strength_named(ds), "strength", ds);
      d.backend = x.value("backend", std::string());
      d.seconds = x.value("seconds", 0.0);
      d.via = x.value("via", std::string());
      d.instances = x.value("instances", 0L);
      d.recheck = x.value("recheck", std::string());
      v.degrees.push_back(d);
    }
  if (j.contains("parts"))
    for (const auto& x : j["parts"]) {
      PartVerdict p;
      p.label = x.at("label").get<std::string>();
      p.direction = x.value("direction", std::string());
      if (file)
        for (const auto& inst : file->instances)
          for (const auto& part : inst.parts)
            if (part.label == p.label) p.families = inst.families;
      const std::string pv = x.at("verdict").get<std::string>(), ps = x.value("strength", std::string());
      p.verdict = named(outcome_named(pv), "verdict", pv);
      p.strength = named(strength_named(ps), "strength", ps);
      p.reason = x.at("reason").get<std::string>();
      p.recheck = x.value("recheck", std::string());
      p.backend = x.value("backend", std::string());
      p.encoding = x.value("encoding", std::string());
      p.seconds = x.value("seconds", 0.0);
      p.effort = x.value("rlimit", 0L);
      if (x.contains("agreed_by")) p.agreed = x["agreed_by"].get<std::vector<std::string>>();
      if (x.contains("stored_proof")) p.stored = stored_ref_of(x["stored_proof"]);
      p.instances = x.value("instances", 0L);
      p.normalised = x.value("normalised", std::string());
      p.by_symmetry = x.value("by_symmetry", std::string());
      p.positivity = x.value("positivity", std::string());
      p.hermite = x.value("hermite", std::string());
      v.parts.push_back(p);
    }
  return v;
}

ordered_json point_json(const Point& p) {
  auto a = ordered_json::array();
  for (const auto& q : p.values) a.push_back(to_string(q));
  return a;
}

Point point_from_json(const ordered_json& j, const Claim& c, const std::string& what) {
  Point p;
  for (const auto& x : j) p.values.push_back(parse_rational(x.get<std::string>(), what));
  STABGEOM_CHECK(p.values.size() == c.parameters.size(), what + " has the wrong number of values");
  return p;
}

ordered_json to_json(const Answered& x) {
  const auto& a = x.attempt;
  ordered_json j{{"backend", x.backend},
                 {"answer", std::string(solve::to_string(a.answer))},
                 {"encoding", std::string(solve::to_string(a.encoding))},
                 {"seconds", a.seconds},
                 {"note", a.note},
                 {"smt2", a.smt2},
                 {"qepcad", a.qepcad},
                 {"qepcad_cells", a.qepcad_cells},
                 {"effort", a.effort},
                 {"cut", a.cut}};
  if (a.model) j["model"] = point_json(*a.model);
  return j;
}

Answered answered_from_json(const ordered_json& j, const Claim& c) {
  Answered x;
  x.backend = j.at("backend").get<std::string>();
  auto& a = x.attempt;
  const std::string answer = j.at("answer").get<std::string>(), encoding = j.at("encoding").get<std::string>();
  a.answer = named(solve::answer_named(answer), "prover answer", answer);
  a.encoding = named(solve::encoding_named(encoding), "encoding", encoding);
  a.seconds = j.at("seconds").get<double>();
  a.note = j.at("note").get<std::string>();
  a.smt2 = j.at("smt2").get<std::string>();
  a.qepcad = j.at("qepcad").get<std::string>();
  a.qepcad_cells = j.at("qepcad_cells").get<long>();
  a.effort = j.at("effort").get<long>();
  a.cut = j.at("cut").get<bool>();
  if (j.contains("model")) a.model = point_from_json(j["model"], c, "a prover's model");
  return x;
}

}  // namespace stabgeom::proofs
