#include "reports/text.hpp"

#include "reports/escape.hpp"

namespace stabgeom::reports {

std::string parts_text(const proofs::Verdict& v) {
  std::string t;
  for (const auto& p : v.parts) {
    t += "  " + p.label + ": " + proofs::verdict_label(p.verdict, p.strength);
    if (!p.by_symmetry.empty()) t += " — from " + p.by_symmetry + "'s proof, by the declared symmetry";
    if (!p.recheck.empty()) t += " — re-check: " + p.recheck;
    t += "\n";
  }
  return t;
}

std::string verdict_text(const proofs::Claim& c, const proofs::Verdict& v) {
  std::string t = c.id + ": " + proofs::verdict_label(v.verdict, v.strength) + "\n  " + v.reason + '\n';
  if (v.certificate) t += "  re-check: " + v.certificate->recheck + '\n';
  // A claim file's strings on one line each (escape.hpp): none prints a line of its own.
  if (v.verdict == proofs::Outcome::refuted && c.fails_where) t += "  fails: " + one_line(*c.fails_where) + '\n';
  if (v.verdict == proofs::Outcome::refuted && c.corrected_by) t += "  corrected form: " + one_line(*c.corrected_by) + '\n';
  if (const std::string d = proofs::degree_summary(v); !d.empty()) t += "  by degree: " + d + '\n';
  for (const proofs::Use& u : v.uses) t += "  uses: " + one_line(u.claim) + " (" + one_line(proofs::use_status(u)) + ")\n";
  if (!v.resumed_from.empty()) t += "  resumed from the checkpoint " + one_line(v.resumed_from) + " (not judged again by this run)\n";
  return t + parts_text(v);
}

std::string file_verdict_text(const std::string& path, const proofs::Claim& c, const proofs::Verdict& v,
                              const std::string& status) {
  std::string t = path + ": " + c.id + ": " + proofs::verdict_label(v.verdict, v.strength) + " — " + status + "\n  " +
                  v.reason + "\n";
  if (v.certificate) t += "  re-check: " + v.certificate->recheck + "\n";
  return t + parts_text(v);
}

std::string evaluation_text(const proofs::Claim& c, const proofs::Point& p, const proofs::Evaluation& e) {
  std::string t = c.id + " at " + proofs::format_point(c, p) + '\n';
  t += "  hypothesis: " + std::string(proofs::to_string(e.hypothesis)) + ", conclusion: " +
       std::string(proofs::to_string(e.conclusion)) + (e.violated() ? "  => VIOLATED (exact)" : "") + '\n';
  t += "  " + e.detail + '\n';
  for (const auto& f : e.formulas)
    t += "  " + f.name + ": printed " + f.printed + ", computed " + f.computed + (f.equal ? " (equal)" : " (DIFFERENT)") + '\n';
  for (const auto& w : e.witnesses) t += "  " + w.what + ": " + w.value + (w.recheck.empty() ? "" : "\n    re-check: " + w.recheck) + '\n';
  return t;
}

}  // namespace stabgeom::reports
