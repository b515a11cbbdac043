#include "run/prove_units.hpp"

#include <cctype>
#include <map>

#include "geom/error.hpp"
#include "proofs/digest.hpp"
#include "run/cluster.hpp"

namespace stabgeom::run::prove_units {

Json answer(const proofs::FileClaim::Part& part, const std::vector<proofs::Step>& steps, std::size_t k,
            const std::vector<Json>& waited) {
  const proofs::Step& step = steps.at(k);
  std::vector<std::optional<proofs::Answered>> by_step(steps.size());
  STABGEOM_CHECK(waited.size() == step.unless_sat_of.size(), "a prover unit gets the answers it waits for");
  for (std::size_t i = 0; i < waited.size(); ++i) {
    const Json& ok = cluster::raise(waited[i]);
    if (ok.value("asked", true)) by_step[step.unless_sat_of[i]] = proofs::answered_from_json(ok, part.claim);
  }
  if (!proofs::asked(step, by_step)) return Json{{"asked", false}};
  return proofs::to_json(proofs::ask(part, step));
}

proofs::Verdict verdict(const proofs::FileClaim::Part& part, const proofs::ProveOptions& po, const std::vector<Json>& answers,
                        std::vector<std::pair<std::string, std::string>>* files, std::vector<proofs::StoredProof>* stored,
                        const proofs::Verdict* sampled) {
  std::vector<proofs::Answered> said;
  for (const auto& a : answers) {
    const Json& ok = cluster::raise(a);
    if (ok.value("asked", true)) said.push_back(proofs::answered_from_json(ok, part.claim));
  }
  std::vector<proofs::SolverInput> inputs;
  proofs::Verdict v;
  try {
    v = proofs::conclude(part, po, said, &inputs, sampled);
  } catch (const proofs::Disagreement& d) {
    throw InternalError(std::string(d.what()) + "; both inputs are in " + proofs::save_disagreement(d));
  }
  if (!files) return v;
  const std::string& id = part.claim.id;
  const std::string what = id + (part.label.empty() ? "" : " (" + part.label + ")") +
                           (part.statement.scaling ? ", scale-normalised: " + part.statement.scaling->declared : "");
  const bool proved = v.strength == proofs::Strength::proved && v.method == proofs::Method::prove;
  const std::string winner = v.backend.rfind("qepcad", 0) == 0 ? "qepcad" : "smt2";
  // z3's attempts that spent their whole resource limit, keyed like proofs: verify need not
  // spend that effort on them again.
  std::map<std::string, std::pair<long, double>> spent;  // by encoding: the rlimit spent, or the cap that cut it
  for (const auto& a : said) {
    if (a.attempt.answer != proofs::solve::Answer::unknown || !a.attempt.qepcad.empty()) continue;
    const std::string e(proofs::solve::to_string(a.attempt.encoding));
    if (a.attempt.cut) spent[e] = {0, po.timeout};
    else if (po.rlimit > 0 && a.attempt.effort >= po.rlimit) spent[e] = {po.rlimit, 0};
  }
  for (const auto& in : inputs) {
    const std::string stem = solver_input_stem(id, in.label) + "." + in.encoding;
    const std::string file = "claims/" + stem + (in.format == "qepcad" ? ".qepcad" : ".smt2");
    const std::string digest = proofs::sha256_digest(in.format == "smt2" ? proofs::solve::without_options(in.text) : in.text);
    if (stored && proved && in.format == winner && in.encoding == v.encoding)
      stored->push_back({id, part.label, "unsat", 0, 0, in.format, in.encoding, v.backend, digest, file, in.qepcad_cells, v.seconds,
                         v.agreed});
    else if (stored && !proved && in.format == "smt2" && spent.count(in.encoding))
      stored->push_back({id, part.label, "unknown", spent[in.encoding].first, spent[in.encoding].second, in.format, in.encoding,
                         proofs::solve::z3_version(), digest, file, 0, 0, {}});
    if (in.format == "qepcad") {
      // QEPCAD B reads no comments: its informal description (the first line) says what it is.
      const std::string name = stem + ".qepcad";
      files->push_back({name, in.text});
      files->push_back({name + ".sh", "# " + what + ": QEPCAD B on the negation; FALSE is a proof.\n" +
                                          proofs::solve::qepcad_command(name, in.qepcad_cells) + "\n"});
    } else {
      const std::string name = stem + ".smt2";
      files->push_back({name, "; " + what + ", the " + in.encoding + " encoding of the negation: unsat is a proof.\n" +
                                  "; rerun without stabgeom: z3 " + name + "\n" + in.text});
    }
  }
  return v;
}

std::string solver_input_stem(std::string_view id, std::string_view label) {
  std::string piece;
  for (std::size_t i = 0; i < label.size(); ++i) {
    const char ch = label[i];
    if (label.compare(i, 2, "=>") == 0) piece += "forward", ++i;
    else if (label.compare(i, 2, "<=") == 0) piece += "backward", ++i;
    else if (std::isalnum(static_cast<unsigned char>(ch)) || ch == '-') piece += ch;
    else if (ch == ',') piece += '.';
  }
  return std::string(id) + (piece.empty() ? "" : "." + piece);
}

}  // namespace stabgeom::run::prove_units
