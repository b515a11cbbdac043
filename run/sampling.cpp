#include "run/sampling.hpp"

#include <cstdio>
#include <cstdlib>

#include "geom/error.hpp"
#include "run/cluster.hpp"

namespace stabgeom::run::sampling {
namespace {

std::string hex(double x) {
  char b[40];
  std::snprintf(b, sizeof b, "%a", x);
  return b;
}

Json hexes(const std::vector<double>& xs) {
  auto a = Json::array();
  for (const double x : xs) a.push_back(hex(x));
  return a;
}

double real(const Json& j) {
  const std::string t = j.get<std::string>();
  char* end = nullptr;
  const double x = std::strtod(t.c_str(), &end);
  STABGEOM_CHECK(end && *end == '\0', "a search run's number " + t + " does not read back");
  return x;
}

std::vector<double> reals(const Json& a) {
  std::vector<double> u;
  for (const auto& x : a) u.push_back(real(x));
  return u;
}

}  // namespace

long pieces(const proofs::Claim& c, long budget) {
  const long points = proofs::baseline_points(c, budget);
  return (points + proofs::kBaselinePiece - 1) / proofs::kBaselinePiece;
}

Json piece(const proofs::Claim& c, long k, const proofs::VerifyOptions& o) {
  const long points = proofs::baseline_points(c, o.budget);
  const long begin = k * proofs::kBaselinePiece, end = std::min(points, begin + proofs::kBaselinePiece);
  const proofs::BaselinePiece b = proofs::baseline_piece(c, o, begin, end);
  auto point = [](const std::optional<proofs::Point>& p) { return p ? proofs::point_json(*p) : Json(); };
  auto degrees = Json::array();
  for (const auto& d : b.by_degree) degrees.push_back({d.n, d.held, d.decided});
  return Json{{"begin", b.begin},
              {"instances", b.instances},
              {"hypothesis_held", b.hypothesis_held},
              {"decided", b.decided},
              {"hypothesis_undecided", b.hypothesis_undecided},
              {"first_drawn", point(b.first_drawn)},
              {"first_decided", point(b.first_decided)},
              {"undecided_reason", b.undecided_reason},
              {"violated", point(b.violated)},
              {"interrupted", b.interrupted},
              {"by_degree", degrees}};
}

std::vector<proofs::BaselinePiece> pieces_of(const proofs::Claim& c, const std::vector<Json>& results) {
  std::vector<proofs::BaselinePiece> v;
  auto point = [&](const Json& j) -> std::optional<proofs::Point> {
    if (j.is_null()) return std::nullopt;
    return proofs::point_from_json(j, c, "a baseline piece's point");
  };
  for (const auto& r : results) {
    const Json& j = cluster::raise(r);
    proofs::BaselinePiece b;
    b.begin = j.at("begin").get<long>();
    b.instances = j.at("instances").get<long>(), b.hypothesis_held = j.at("hypothesis_held").get<long>();
    b.decided = j.at("decided").get<long>(), b.hypothesis_undecided = j.at("hypothesis_undecided").get<long>();
    b.first_drawn = point(j.at("first_drawn")), b.first_decided = point(j.at("first_decided"));
    b.undecided_reason = j.at("undecided_reason").get<std::string>();
    b.violated = point(j.at("violated"));
    b.interrupted = j.at("interrupted").get<bool>();
    for (const auto& d : j.at("by_degree")) b.by_degree.push_back({d.at(0).get<long>(), d.at(1).get<long>(), d.at(2).get<long>()});
    v.push_back(std::move(b));
  }
  return v;
}

Json search_run(const proofs::Claim& c, const proofs::SearchOptions& so, const std::vector<Json>& piece_results, int r) {
  const std::optional<bool> refuted = proofs::baseline_refutes(pieces_of(c, piece_results));
  if (!refuted) return Json{{"run", nullptr}};  // the verdict is "interrupted"
  const auto run = proofs::search_run(c, so, *refuted, r);
  if (!run) return Json{{"run", nullptr}};
  auto candidates = Json::array();
  for (const auto& x : run->candidates) candidates.push_back(hexes(x));
  return Json{{"run",
               {{"candidates", candidates},
                {"candidate_at", run->candidate_at},
                {"best", hex(run->best)},
                {"best_u", hexes(run->best_u)},
                {"best_at", run->best_at},
                {"evaluations", run->evaluations}}}};
}

std::optional<std::vector<proofs::SearchRunResult>> runs_of(const std::vector<Json>& results) {
  std::vector<proofs::SearchRunResult> v;
  for (const auto& r : results) {
    const Json& j = cluster::raise(r);
    if (j.at("run").is_null()) continue;
    const Json& x = j["run"];
    proofs::SearchRunResult run;
    for (const auto& c : x.at("candidates")) run.candidates.push_back(reals(c));
    run.candidate_at = x.at("candidate_at").get<std::vector<long>>();
    run.best = real(x.at("best"));
    run.best_u = reals(x.at("best_u"));
    run.best_at = x.at("best_at").get<long>();
    run.evaluations = x.at("evaluations").get<long>();
    v.push_back(std::move(run));
  }
  if (v.empty()) return std::nullopt;
  STABGEOM_CHECK(v.size() == results.size(), "some runs of a search were made and some not");
  return v;
}

proofs::Verdict verdict(const proofs::Claim& c, const proofs::SearchOptions& so, bool search,
                        const std::vector<Json>& piece_results, const std::vector<Json>& run_results) {
  proofs::Verdict v = proofs::baseline_verdict(c, {so.seed, so.budget, so.interrupt}, pieces_of(c, piece_results));
  if (!search) return v;
  const auto runs = runs_of(run_results);
  return proofs::search_after(c, so, v, runs ? &*runs : nullptr);
}

}  // namespace stabgeom::run::sampling
