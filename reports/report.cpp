#include "reports/report.hpp"

#include <fmt/format.h>
#include <gmp.h>

#include <filesystem>
#include <fstream>
#include <optional>

#include "geom/curve.hpp"
#include "geom/error.hpp"
#include "geom/region_summary.hpp"
#include "reports/escape.hpp"
#include "reports/output.hpp"
#include "reports/svg.hpp"
#include "proofs/recheck.hpp"
#include "proofs/verdict_json.hpp"
#include "stabgeom/build_info.hpp"

namespace stabgeom::reports {
namespace {

namespace fs = std::filesystem;
using nlohmann::ordered_json;

std::string html(const std::string& s) { return escape_markup(s); }

// A claim id as an HTML id and file name: it is already [a-z0-9._-].
std::string anchor(const std::string& id) { return "claim-" + id; }

std::string verdict_text(const proofs::Verdict& v) {
  return proofs::verdict_label(v.verdict, v.strength);
}

// What a claim's section shows: the point, its evaluation and the plot.
struct Shown {
  std::optional<proofs::Point> point;
  std::string point_role;  // "certificate" or "representative instance"
  proofs::Evaluation evaluation;
  std::string svg;         // empty when there is no plot
  std::string plot_note;   // what the plot shows, or why there is none
};

Shown shown(const proofs::Claim& c, const proofs::Verdict& v, std::uint64_t seed) {
  Shown s;
  if (v.certificate) {
    s.point = v.certificate->point, s.point_role = "certificate";
    s.evaluation = v.certificate->evaluation;
  } else if (v.representative) {
    s.point = v.representative, s.point_role = "representative instance";
    try {
      s.evaluation = c.evaluate(*s.point);
    } catch (const Error& e) {
      s.plot_note = std::string("no plot: the instance could not be evaluated (") + e.what() + ")";
      return s;
    }
  }
  if (!s.point) {
    s.plot_note = "no plot: no point was drawn";
    return s;
  }
  const auto& e = s.evaluation;
  if (!e.plot) {
    s.plot_note = "no plot: this claim is not about a coefficient plane or section";
    return s;
  }
  try {
    geom::SummaryOptions o;
    o.grid = 32, o.segments = 400, o.seed = seed;
    o.polygon.vertices = 400;  // enough for the eye; keeps the committed report small
    for (const auto& m : e.marks) o.show.push_back(m.at);
    const geom::RegionSummary summary = geom::summarise_region(*e.plot, o);
    std::vector<SvgMark> marks;
    for (const auto& m : e.marks) marks.push_back({SvgMark::Kind::point, m.what, to_double(m.at.first), to_double(m.at.second)});
    int cusps = 0, doubles = 0;
    try {
      const geom::ParametricCurve curve = geom::as_parametric(summary.decomposition);
      for (const auto& p : geom::analyse_curve(curve).singular)
        marks.push_back({SvgMark::Kind::cusp, "cusp (singular point) at x = " + fmt::format("{:.6g}", p.t.approx()), p.x, p.y}), ++cusps;
      for (const auto& p : geom::find_self_intersections(curve).points)
        marks.push_back({SvgMark::Kind::double_point, fmt::format("double point, x1 = {:.6g}, x2 = {:.6g}", p.t1, p.t2), p.x, p.y}),
            ++doubles;
    } catch (const Error&) {
      // A degenerate D-curve (a line, a constant): nothing to mark on it.
    }
    std::vector<SvgCurve> curves;
    for (const auto& k : e.curves) curves.push_back({k.what, k.points});
    // A Γ-region is drawn with the Hurwitz region of the same plane beside it.
    const std::optional<SvgOutline> outline = hurwitz_outline(*e.plot);
    s.svg = region_svg(*e.plot, summary, marks, "plot-" + c.id, curves, outline ? &*outline : nullptr);
    const std::string stable_set = e.plot->gamma.is_hurwitz()
                                       ? std::string("the stable set (shaded)")
                                       : "the stable set with every root in " + e.plot->gamma.region_text() + " (" +
                                             e.plot->gamma.spec() + ", exact, shaded orange), the Hurwitz stable set (grey)";
    s.plot_note = fmt::format(
        "The {} at the {}: {}, the D-curve (red) with {} cusp(s) (green) and {} double point(s) "
        "(purple), boundary lines (dashed), {} stable component(s), each with a stable witness (blue){}{}.",
        e.plot->k1_name.empty() ? std::string("section") : "(" + e.plot->k1_name + ", " + e.plot->k2_name + ") plane",
        s.point_role, stable_set, cusps, doubles, summary.topology.components,
        e.marks.empty() ? "" : ", the instance's point (cross)",
        e.curves.empty() ? "" : ", " + e.curves.front().what + " (orange, dashed; floating, for the eye)");
  } catch (const Error& err) {
    s.plot_note = std::string("no plot: ") + err.what();
  }
  return s;
}

std::string parameter_space(const proofs::Claim& c) {
  std::string o;
  for (const auto& p : c.parameters)
    o += p.name + (p.lo == p.hi ? " = " + to_string(p.lo) : " in [" + to_string(p.lo) + ", " + to_string(p.hi) + "]") +
         (p.integer ? " (integer)" : "") + "; ";
  if (!o.empty()) o.resize(o.size() - 2);
  return o;
}

std::string params_text(const proofs::Claim& c, const proofs::Point& p) { return proofs::format_point(c, p); }

// ---- HTML ----

const char* const kStyle = R"(body{font-family:sans-serif;max-width:72em;margin:2em auto;padding:0 1em;color:#222}
table{border-collapse:collapse;margin:1em 0}td,th{border:1px solid #ccc;padding:.3em .5em;text-align:left;vertical-align:top}
th{background:#f3f3f3}code,pre{background:#f6f6f6;font-size:.92em}pre{padding:.5em;overflow-x:auto;white-space:pre-wrap}
.refuted{color:#b00;font-weight:bold}.confirmed{color:#070;font-weight:bold}.inconclusive{color:#a60;font-weight:bold}
section{border-top:2px solid #ddd;margin-top:2em}.plot{margin:1em 0}.note{color:#555;font-size:.92em})";

// "n = 1: confirmed (exact-instances); n = 2: refuted; ...": a claim judged in parts.
std::string parts_text(const proofs::Verdict& v) {
  std::string o;
  for (const auto& p : v.parts)
    o += (o.empty() ? "" : "; ") + p.label + ": " + proofs::verdict_label(p.verdict, p.strength) +
         (p.by_symmetry.empty() ? "" : " (from " + p.by_symmetry + "'s proof, by the declared symmetry)");
  return o;
}

std::string html_section(const ReportEntry& en, const Shown& s, const RunRecord& run) {
  const auto& c = *en.claim;
  const auto& v = en.verdict;
  std::string o = "<section id=\"" + html(anchor(c.id)) + "\">\n<h2>" + html(c.id) + "</h2>\n";
  o += "<p><span class=\"" + std::string(proofs::to_string(v.verdict)) + "\">" + html(verdict_text(v)) + "</span></p>\n";
  o += "<table>\n";
  o += "<tr><th>statement (as printed)</th><td>" + html(c.statement) + "</td></tr>\n";
  o += "<tr><th>source</th><td>" + html(c.source) + "</td></tr>\n";
  o += "<tr><th>reading</th><td>" + html(c.reading) + "</td></tr>\n";
  if (!c.formula.empty()) o += "<tr><th>formula</th><td><code>" + html(c.formula) + "</code></td></tr>\n";
  if (const std::string d = proofs::degree_summary(v); !d.empty()) o += "<tr><th>by degree</th><td>" + html(d) + "</td></tr>\n";
  if (!v.parts.empty()) o += "<tr><th>parts</th><td>" + html(parts_text(v)) + "</td></tr>\n";
  for (const proofs::Use& u : v.uses)
    o += "<tr><th>uses</th><td><a href=\"#" + html(anchor(u.claim)) + "\">" + html(u.claim) + "</a> (" + html(proofs::use_status(u)) +
         ")</td></tr>\n";
  o += "<tr><th>parameter space</th><td>" + html(parameter_space(c)) + "</td></tr>\n";
  o += "<tr><th>normalisation</th><td>" + html(c.normalisation) + "</td></tr>\n";
  o += "<tr><th>reason</th><td>" + html(v.reason) + "</td></tr>\n";
  if (v.verdict == proofs::Outcome::refuted && c.fails_where) o += "<tr><th>fails where</th><td>" + html(*c.fails_where) + "</td></tr>\n";
  if (c.corrected_by)
    o += "<tr><th>corrected form</th><td><a href=\"#" + html(anchor(*c.corrected_by)) + "\">" + html(*c.corrected_by) +
         "</a></td></tr>\n";
  if (v.worst_case)
    o += "<tr><th>worst case found by the search</th><td><code>" + html(proofs::format_point(c, v.worst_case->point)) +
         "</code>: hypothesis " + std::string(proofs::to_string(v.worst_case->evaluation.hypothesis)) + ", conclusion " +
         std::string(proofs::to_string(v.worst_case->evaluation.conclusion)) + " (exact); " +
         html(v.worst_case->evaluation.detail) + "; re-check: <code>" + html(v.worst_case->recheck) + "</code></td></tr>\n";
  if (!v.resumed_from.empty())
    o += "<tr><th>resumed</th><td>from the checkpoint <code>" + html(v.resumed_from) +
         "</code>: not judged again by this run</td></tr>\n";
  o += "<tr><th>rerun the search</th><td><code>" + html(rerun_command(c, run)) + "</code></td></tr>\n";
  o += "</table>\n";
  if (s.point) {
    o += "<h3>" + html(s.point_role) + "</h3>\n<table>\n";
    for (std::size_t i = 0; i < c.parameters.size(); ++i)
      o += "<tr><th>" + html(c.parameters[i].name) + "</th><td><code>" + html(to_string((*s.point)[i])) + "</code></td></tr>\n";
    o += "</table>\n";
    o += "<p>Re-check without searching: <code>" + html(proofs::check_command(c, *s.point)) + "</code></p>\n";
    const auto& e = s.evaluation;
    o += "<p>hypothesis: " + std::string(proofs::to_string(e.hypothesis)) +
         ", conclusion: " + std::string(proofs::to_string(e.conclusion)) + (e.violated() ? " (violated, exact)" : "") +
         "</p>\n<pre>" + html(e.detail) + "</pre>\n";
    if (!e.formulas.empty()) {
      o += "<table>\n<tr><th>formula</th><th>printed</th><th>computed</th><th>equal</th></tr>\n";
      for (const auto& f : e.formulas)
        o += "<tr><td>" + html(f.name) + "</td><td>" + html(f.printed) + "</td><td>" + html(f.computed) + "</td><td>" +
             (f.equal ? "yes" : "no") + "</td></tr>\n";
      o += "</table>\n";
    }
    if (!e.witnesses.empty()) {
      o += "<table>\n<tr><th>witness</th><th>value</th><th>re-check</th></tr>\n";
      for (const auto& w : e.witnesses)
        o += "<tr><td>" + html(w.what) + "</td><td><code>" + html(w.value) + "</code></td><td><code>" + html(w.recheck) +
             "</code></td></tr>\n";
      o += "</table>\n";
    }
  }
  if (v.found && v.certificate && v.found->point.values != v.certificate->point.values)
    o += "<p>As first found, before shrinking: <code>" + html(params_text(c, v.found->point)) + "</code></p>\n";
  if (c.proof) o += "<h3>proof</h3>\n<p>" + html(*c.proof) + "</p>\n";
  if (!s.svg.empty()) o += "<div class=\"plot\">\n" + s.svg + "</div>\n";
  o += "<p class=\"note\">" + html(s.plot_note) + "</p>\n";
  o += "</section>\n";
  return o;
}

std::string build_text() {
  return fmt::format("stabgeom {} ({}); CGAL {}, NLopt {}, Eigen {}, GMP {}", build::version, build::git_hash(),
                     build::cgal_version, build::nlopt_version, build::eigen_version, gmp_version);
}

std::string html_page(const std::vector<ReportEntry>& entries, const std::vector<Shown>& shown_entries,
                      const RunRecord& run) {
  int refuted = 0, confirmed = 0, inconclusive = 0;
  for (const auto& e : entries)
    (e.verdict.verdict == proofs::Outcome::refuted ? refuted : e.verdict.verdict == proofs::Outcome::confirmed ? confirmed : inconclusive) += 1;
  std::string o = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>stabgeom verification "
                  "report</title>\n<style>\n" +
                  std::string(kStyle) + "\n</style>\n</head>\n<body>\n<h1>stabgeom verification report</h1>\n";
  o += fmt::format("<p>{} claims: {} refuted, {} confirmed, {} inconclusive. Seed {}, budget {}, method {}.</p>\n",
                   entries.size(), refuted, confirmed, inconclusive, run.seed, run.budget, proofs::to_string(run.method));
  o += "<p data-volatile>Build: " + html(build_text()) + "; started " + html(run.started) +
       fmt::format(", {:.1f} s in all.", run.seconds) + "</p>\n";
  o += "<p>Exact arithmetic decides every verdict: a refuted claim carries rational parameters and witnesses, and "
       "the command that re-checks them without searching. Lines marked as volatile (times, build) are the only ones "
       "that change between runs with the same seed.</p>\n";
  o += "<table>\n<tr><th>id</th><th>source</th><th>statement</th><th>verdict</th><th>strength</th><th>time</th></tr>\n";
  for (const auto& e : entries) {
    const auto& c = *e.claim;
    o += "<tr><td><a href=\"#" + html(anchor(c.id)) + "\">" + html(c.id) + "</a></td><td>" + html(c.source) + "</td><td>" +
         html(c.statement) + "</td><td class=\"" + std::string(proofs::to_string(e.verdict.verdict)) + "\">" +
         html(std::string(proofs::to_string(e.verdict.verdict))) + "</td><td>" +
         html(std::string(proofs::to_string(e.verdict.strength))) + "</td>\n";
    o += fmt::format("<td data-volatile>{:.2f} s</td></tr>\n", e.seconds);
  }
  o += "</table>\n";
  for (std::size_t i = 0; i < entries.size(); ++i) o += html_section(entries[i], shown_entries[i], run);
  o += "</body>\n</html>\n";
  return o;
}

// ---- Markdown ----

std::string markdown_page(const ReportEntry& en, const Shown& s, const RunRecord& run) {
  const auto& c = *en.claim;
  const auto& v = en.verdict;
  // Every string of the claim escaped (escape.hpp): none can start a line of its own, such
  // as a forged verdict line, nor carry HTML.
  const auto md = [](const std::string& t) { return escape_markdown(t); };
  const auto code = [](const std::string& t) { return markdown_code(t); };
  std::string o = "# " + md(c.id) + "\n\n**" + verdict_text(v) + "**\n\n";
  o += "- statement (as printed): " + md(c.statement) + "\n- source: " + md(c.source) + "\n- reading: " + md(c.reading) +
       "\n- parameter space: " + md(parameter_space(c)) + "\n- normalisation: " + md(c.normalisation) + "\n- reason: " +
       md(v.reason) + "\n";
  if (!c.formula.empty()) o += "- formula: " + code(c.formula) + "\n";
  if (const std::string d = proofs::degree_summary(v); !d.empty()) o += "- by degree: " + md(d) + "\n";
  if (!v.parts.empty()) o += "- parts: " + md(parts_text(v)) + "\n";
  for (const proofs::Use& u : v.uses) o += "- uses: [" + md(u.claim) + "](" + u.claim + ".md) (" + md(proofs::use_status(u)) + ")\n";
  if (v.verdict == proofs::Outcome::refuted && c.fails_where) o += "- fails where: " + md(*c.fails_where) + "\n";
  if (c.corrected_by) o += "- corrected form: [" + md(*c.corrected_by) + "](" + *c.corrected_by + ".md)\n";
  if (v.worst_case)
    o += "- worst case found by the search: " + code(proofs::format_point(c, v.worst_case->point)) + ": hypothesis " +
         std::string(proofs::to_string(v.worst_case->evaluation.hypothesis)) + ", conclusion " +
         std::string(proofs::to_string(v.worst_case->evaluation.conclusion)) + " (exact); re-check: " +
         code(v.worst_case->recheck) + "\n";
  if (!v.resumed_from.empty()) o += "- resumed from the checkpoint " + code(v.resumed_from) + " (not judged again by this run)\n";
  o += "- rerun the search: " + code(rerun_command(c, run)) + "\n";
  if (s.point) {
    o += "\n## " + md(s.point_role) + "\n\n```\n" + visible(params_text(c, *s.point)) + "\n```\n\nRe-check without searching: " +
         code(proofs::check_command(c, *s.point)) + "\n\n";
    const auto& e = s.evaluation;
    o += "hypothesis: " + std::string(proofs::to_string(e.hypothesis)) + ", conclusion: " +
         std::string(proofs::to_string(e.conclusion)) + (e.violated() ? " (violated, exact)" : "") + "\n\n```\n" +
         visible(e.detail) + "\n```\n";
    for (const auto& f : e.formulas)
      o += "\n- " + md(f.name) + ": printed " + code(f.printed) + ", computed " + code(f.computed) + (f.equal ? " (equal)" : " (different)");
    if (!e.formulas.empty()) o += "\n";
    for (const auto& w : e.witnesses)
      o += "\n- " + md(w.what) + (w.value.empty() ? "" : ": " + code(w.value)) + (w.recheck.empty() ? "" : "; re-check: " + code(w.recheck));
    if (!e.witnesses.empty()) o += "\n";
  }
  if (v.found && v.certificate && v.found->point.values != v.certificate->point.values)
    o += "\nAs first found, before shrinking: " + code(params_text(c, v.found->point)) + "\n";
  if (c.proof) o += "\n## proof\n\n" + escape_markdown_block(*c.proof) + "\n";
  o += "\n" + (s.svg.empty() ? std::string() : "![plot](" + c.id + ".svg)\n\n") + s.plot_note + "\n";
  return o;
}

// ---- JSON, JUnit, run record ----

std::string report_json(const std::vector<ReportEntry>& entries, const std::vector<Shown>& shown_entries,
                        const RunRecord& run) {
  auto claims = ordered_json::array();
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const auto& e = entries[i];
    ordered_json j = proofs::to_json(*e.claim, e.verdict);
    j["rerun"] = rerun_command(*e.claim, run);
    if (!e.verdict.certificate && shown_entries[i].point)
      j["representative"] = proofs::evaluation_json(*e.claim, *shown_entries[i].point, shown_entries[i].evaluation);
    j["plot"] = shown_entries[i].svg.empty() ? ordered_json(nullptr) : ordered_json(e.claim->id + ".svg");
    claims.push_back(j);
  }
  return ordered_json{{"schema", "stabgeom-report/1"},
                      {"seed", run.seed},
                      {"budget", run.budget},
                      {"method", proofs::to_string(run.method)},
                      {"claims", claims}}
             .dump(2) +
         "\n";
}

std::string xml(const std::string& s) { return html(s); }

std::string junit(const std::vector<ReportEntry>& entries, const RunRecord& run) {
  int failures = 0, skipped = 0;
  for (const auto& e : entries) {
    failures += e.verdict.verdict == proofs::Outcome::refuted;
    skipped += e.verdict.verdict == proofs::Outcome::inconclusive;
  }
  std::string o = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  o += fmt::format("<testsuites><testsuite name=\"stabgeom\" tests=\"{}\" failures=\"{}\" skipped=\"{}\" time=\"{:.3f}\">\n",
                   entries.size(), failures, skipped, run.seconds);
  for (const auto& e : entries) {
    const auto& c = *e.claim;
    o += fmt::format("<testcase classname=\"{}\" name=\"{}\" time=\"{:.3f}\">", xml(c.id.substr(0, c.id.find('.'))),
                     xml(c.id), e.seconds);
    if (e.verdict.verdict == proofs::Outcome::refuted)
      o += "<failure message=\"refuted\">" + xml(e.verdict.reason + "\nre-check: " + e.verdict.certificate->recheck) +
           "</failure>";
    else if (e.verdict.verdict == proofs::Outcome::inconclusive)
      o += "<skipped message=\"inconclusive\">" + xml(e.verdict.reason) + "</skipped>";
    else
      o += "<system-out>" + xml(verdict_text(e.verdict)) + "</system-out>";
    o += "</testcase>\n";
  }
  o += "</testsuite></testsuites>\n";
  return o;
}

std::string run_json(const std::vector<ReportEntry>& entries, const RunRecord& run) {
  auto times = ordered_json::array();
  for (const auto& e : entries) times.push_back({{"id", e.claim->id}, {"seconds", e.seconds}});
  auto units = ordered_json::array();
  for (const auto& u : run.units) units.push_back({{"claim", u.claim}, {"part", u.part}, {"seconds", u.seconds}});
  auto work = ordered_json::array();
  for (const auto& w : run.work)
    work.push_back({{"claim", w.claim}, {"part", w.part}, {"what", w.what}, {"stage", w.stage}, {"seconds", w.seconds}});
  return ordered_json{{"schema", "stabgeom-run/1"},
                      {"version", build::version},
                      {"git_hash", build::git_hash()},
                      {"libraries",
                       {{"cgal", build::cgal_version},
                        {"nlopt", build::nlopt_version},
                        {"eigen", build::eigen_version},
                        {"gmp", gmp_version}}},
                      {"seed", run.seed},
                      {"budget", run.budget},
                      {"method", proofs::to_string(run.method)},
                      {"threads", run.threads},
                      {"started", run.started},
                      {"seconds", run.seconds},
                      {"claims", times},
                      {"ranks", run.ranks},
                      {"units", units},
                      {"work_units", work}}
             .dump(2) +
         "\n";
}

void put(const fs::path& path, const std::string& content) {
  std::ofstream out(path, std::ios::binary);
  out << content;
  if (!out.flush()) throw std::runtime_error("cannot write " + path.string());
}

}  // namespace

std::string rerun_command(const proofs::Claim& c, const RunRecord& run) {
  return proofs::recheck::rerun(c.id, c.file,
                                {run.method, run.seed, run.budget, run.prove, run.timeout, proofs::to_string(run.backend),
                                 run.no_prove, run.effort});
}

void write_report(const std::string& dir, const std::vector<ReportEntry>& entries, const RunRecord& run,
                  const std::string& option) {
  std::vector<Shown> shown_entries;
  for (const auto& e : entries) shown_entries.push_back(shown(*e.claim, e.verdict, run.seed));

  // Unique temporary directory, marker, atomic swap (output.hpp).
  write_report_dir(dir, option, [&](const std::string& where) {
    const fs::path tmp(where);
    try {
      fs::create_directories(tmp / "claims");
      put(tmp / "index.html", html_page(entries, shown_entries, run));
      put(tmp / "report.json", report_json(entries, shown_entries, run));
      put(tmp / "junit.xml", junit(entries, run));
      put(tmp / "run.json", run_json(entries, run));
      if (run.method == proofs::Method::prove || run.prove) {
        std::vector<proofs::StoredProof> proofs;
        for (const auto& e : entries) proofs.insert(proofs.end(), e.proofs.begin(), e.proofs.end());
        put(tmp / "store.json", proofs::store_index(proofs));
      }
      for (std::size_t i = 0; i < entries.size(); ++i) {
        const std::string& id = entries[i].claim->id;
        put(tmp / "claims" / (id + ".md"), markdown_page(entries[i], shown_entries[i], run));
        if (!shown_entries[i].svg.empty()) put(tmp / "claims" / (id + ".svg"), shown_entries[i].svg);
        for (const auto& [name, content] : entries[i].files) put(tmp / "claims" / name, content);
      }
    } catch (const std::exception& e) {
      fail("cannot-write", option, dir, std::string("the report cannot be written: ") + e.what(), "a writable directory");
    }
  });
}

}  // namespace stabgeom::reports
