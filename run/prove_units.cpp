#include "run/prove_units.hpp"

#include <cctype>

#include "geom/error.hpp"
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
                        std::vector<std::pair<std::string, std::string>>* files) {
  std::vector<proofs::Answered> said;
  for (const auto& a : answers) {
    const Json& ok = cluster::raise(a);
    if (ok.value("asked", true)) said.push_back(proofs::answered_from_json(ok, part.claim));
  }
  std::vector<proofs::SolverInput> inputs;
  proofs::Verdict v;
  try {
    v = proofs::conclude(part, po, said, &inputs);
  } catch (const proofs::Disagreement& d) {
    throw InternalError(std::string(d.what()) + "; both inputs are in " + proofs::save_disagreement(d));
  }
  if (!files) return v;
  const std::string& id = part.claim.id;
  const std::string what = id + (part.label.empty() ? "" : " (" + part.label + ")");
  for (const auto& in : inputs) {
    const std::string stem = solver_input_stem(id, in.label) + "." + in.encoding;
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
