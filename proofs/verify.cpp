#include "proofs/verify.hpp"

#include <algorithm>
#include <cmath>

#include "geom/error.hpp"
#include "geom/stop.hpp"
#include "proofs/certify.hpp"
#include "proofs/enum_names.hpp"
#include "proofs/recheck.hpp"
#include "proofs/splitmix.hpp"

namespace stabgeom::proofs {

std::string use_status(const Use& u) {
  const std::string by = u.by == "this run" ? "by this run" : "by the proof store " + u.by;
  if (u.by.empty()) return "not judged by this run, which reads no proof store";
  return u.proved ? "every part proved: " + by : "not every part proved " + by;
}

namespace {

std::uint64_t fnv1a(std::string_view s) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : s) h = (h ^ c) * 0x100000001b3ULL;
  return h;
}

// (draws_per_point below counts the numbers this takes: keep the two together.)
Point draw(const Claim& c, SplitMix& rng) {
  Point p;
  for (const Parameter& par : c.parameters) {
    if (par.lo == par.hi) {
      p.values.push_back(par.lo);
      continue;
    }
    const double u = rng.uniform();
    if (par.integer) {
      p.values.push_back(Q(static_cast<long>(parameter_at(par, u))));
      continue;
    }
    // A parameter with boundary cases sits on one of them in a quarter of the draws.
    if (!par.special.empty()) {
      const std::uint64_t r = rng.next();
      if (r % 4 == 0) {
        p.values.push_back(par.special[(r / 4) % par.special.size()]);
        continue;
      }
    }
    // A short rational: the simplest within 2^-12, so that certificates stay short.
    p.values.push_back(rational_near(par, parameter_at(par, u)));
  }
  // A claim with samplers: three quarters of the draws made by one of them, from this
  // point (their hypotheses are what uniform draws almost never meet).
  if (!c.samplers.empty()) {
    const std::uint64_t r = rng.next(), word = rng.next();  // two numbers, always
    if (r % 4 != 0)
      if (auto q = c.samplers[(r / 4) % c.samplers.size()].draw(p, word)) p = *q;
  }
  // A claim with boundary manifolds: a quarter of the draws moved onto one of them (an
  // eighth with samplers, whose points are scarcer).
  if (!c.boundaries.empty()) {
    const std::uint64_t r = rng.next(), share = c.samplers.empty() ? 4 : 8;
    if (r % share == 0)
      if (auto q = c.boundaries[(r / share) % c.boundaries.size()].project(p)) return *q;
  }
  return p;
}

// How many numbers draw() takes from the generator: the same for every point of a claim.
std::uint64_t draws_per_point(const Claim& c) {
  std::uint64_t n = (c.boundaries.empty() ? 0 : 1) + (c.samplers.empty() ? 0 : 2);
  for (const Parameter& par : c.parameters)
    if (par.lo != par.hi) n += par.integer || par.special.empty() ? 1 : 2;
  return n;
}

}  // namespace

constexpr NameTable<Outcome, 3> kOutcomeNames{
    {{Outcome::confirmed, "confirmed"}, {Outcome::refuted, "refuted"}, {Outcome::inconclusive, "inconclusive"}}};
constexpr NameTable<Strength, 5> kStrengthNames{{{Strength::none, ""},
                                                 {Strength::proved, "proved"},
                                                 {Strength::argued, "argued"},
                                                 {Strength::exact_instances, "exact-instances"},
                                                 {Strength::no_counterexample, "no-counterexample"}}};
constexpr NameTable<Method, 3> kMethodNames{{{Method::random, "random"}, {Method::search, "search"}, {Method::prove, "prove"}}};

std::string_view to_string(Outcome o) { return name_in(kOutcomeNames, o); }
std::string_view to_string(Strength s) { return name_in(kStrengthNames, s); }
std::string_view to_string(Method m) { return name_in(kMethodNames, m); }
std::optional<Outcome> outcome_named(std::string_view name) { return value_in(kOutcomeNames, name); }
std::optional<Strength> strength_named(std::string_view name) { return value_in(kStrengthNames, name); }
std::optional<Method> method_named(std::string_view name) { return value_in(kMethodNames, name); }

std::string method_label(const Verdict& v) { return std::string(to_string(v.method)) + (v.no_margin ? " (no margin)" : ""); }

std::string verdict_label(Outcome o, Strength s) {
  std::string r(to_string(o));
  if (s != Strength::none) r += " (" + std::string(to_string(s)) + ")";
  return r;
}

int badness(Outcome o, Strength s) {
  if (o == Outcome::refuted) return 0;
  if (o == Outcome::inconclusive) return 1;
  switch (s) {
    case Strength::no_counterexample: return 2;
    case Strength::exact_instances: return 3;
    case Strength::argued: return 4;
    case Strength::proved: return 5;
    case Strength::none: return 2;
  }
  return 2;
}

std::vector<DegreeVerdict> degrees_of(const Verdict& v) {
  if (!v.degrees.empty()) return v.degrees;
  std::vector<DegreeVerdict> out;
  for (const auto& p : v.parts) {
    if (p.families.size() != 1) return {};
    const long n = p.families[0].second;
    DegreeVerdict d{n, p.verdict, p.strength, p.backend, p.seconds, "", p.strength == Strength::exact_instances ? p.instances : 0,
                    p.recheck};
    if (out.empty() || out.back().n != n) {
      out.push_back(d);
    } else if (badness(p.verdict, p.strength) < badness(out.back().verdict, out.back().strength)) {
      out.back() = d;
    }
  }
  return out;
}

std::optional<std::size_t> degree_parameter(const Claim& claim) {
  for (std::size_t k = 0; k < claim.parameters.size(); ++k) {
    const Parameter& p = claim.parameters[k];
    if (p.name == "n" && p.integer && p.lo < p.hi) return k;
  }
  return std::nullopt;
}

std::string degree_summary(const Verdict& v) {
  const auto d = degrees_of(v);
  std::string out;
  for (std::size_t i = 0; i < d.size();) {
    std::size_t j = i;
    auto same = [&](const DegreeVerdict& a, const DegreeVerdict& b) {
      const bool proof = a.strength == Strength::proved;
      // One run of degrees says one "via": an argued degree of the claim's own is not one
      // argued through an every-n form.
      return a.verdict == b.verdict && a.strength == b.strength && (!proof || a.backend == b.backend) && a.via == b.via &&
             b.n == a.n + 1;
    };
    while (j + 1 < d.size() && same(d[j], d[j + 1])) ++j;
    const std::string what = d[i].verdict == Outcome::confirmed ? std::string(to_string(d[i].strength))
                                                                 : std::string(to_string(d[i].verdict));
    const std::string ns = "n = " + std::to_string(d[i].n) + (j > i ? " … " + std::to_string(d[j].n) : "");
    const bool named = d[i].strength == Strength::proved && !d[i].backend.empty();
    const std::string via = d[i].via.empty() ? "" : (named ? " via " : "via ") + d[i].via;
    out += (out.empty() ? "" : "; ") + what + " for " + ns +
           (named || !via.empty() ? " (" + (named ? d[i].backend : "") + via + ")" : "");
    i = j + 1;
  }
  return out;
}

std::string check_command(const Claim& claim, const Point& p) {
  return recheck::check(claim.file.empty() ? claim.id : claim.file, format_point(claim, p));
}

Certificate certificate_at(const Claim& claim, const Point& p) {
  return Certificate{p, claim.evaluate(p), check_command(claim, p)};
}

long baseline_points(const Claim& claim, long budget) { return is_one_point(claim.parameters) ? 1 : budget; }

namespace {

// The points of a piece, drawn and evaluated (baseline_piece).
template <class Count>
void draw_piece(const Claim& claim, const VerifyOptions& o, long begin, long end, SplitMix& rng, Count& count,
                BaselinePiece& piece) {
  for (long k = begin; k < end; ++k) {
    if (o.interrupt && o.interrupt->load()) {
      piece.interrupted = true;
      return;
    }
    const Point p = draw(claim, rng);
    ++piece.instances;
    BaselinePiece::DegreeCount* at_degree = count(p);
    if (!piece.first_drawn) piece.first_drawn = p;
    Evaluation e;
    try {
      e = claim.evaluate(p);
    } catch (const Error& err) {
      // A point where the claim's objects degenerate: not a counterexample, not decided.
      e.hypothesis = Truth::unknown;
      e.detail = err.what();
    }
    if (e.hypothesis != Truth::yes) {
      if (e.hypothesis == Truth::unknown) {
        ++piece.hypothesis_undecided;
        if (piece.undecided_reason.empty()) piece.undecided_reason = e.detail;
      }
      continue;
    }
    ++piece.hypothesis_held;
    if (at_degree) ++at_degree->held;
    if (e.conclusion == Truth::unknown) {
      if (piece.undecided_reason.empty()) piece.undecided_reason = e.detail;
      continue;
    }
    ++piece.decided;
    if (at_degree) ++at_degree->decided;
    if (!piece.first_decided) piece.first_decided = p;
    if (e.conclusion == Truth::no) {
      piece.violated = p;
      return;
    }
  }
}
}  // namespace

BaselinePiece baseline_piece(const Claim& claim, const VerifyOptions& o, long begin, long end) {
  BaselinePiece piece;
  piece.begin = begin;
  SplitMix rng{o.seed ^ fnv1a(claim.id)};
  // Past the points before this piece: splitmix64 adds a constant per number drawn.
  rng.state += static_cast<std::uint64_t>(begin) * draws_per_point(claim) * 0x9e3779b97f4a7c15ULL;
  const std::optional<std::size_t> degree = degree_parameter(claim);
  auto count = [&](const Point& p) -> BaselinePiece::DegreeCount* {
    if (!degree) return nullptr;
    const long n = p[*degree].get_num().get_si();
    auto& v = piece.by_degree;
    auto it = std::lower_bound(v.begin(), v.end(), n, [](const BaselinePiece::DegreeCount& d, long m) { return d.n < m; });
    if (it == v.end() || it->n != n) it = v.insert(it, {n, 0, 0});
    return &*it;
  };
  // A stop (SIGINT, SIGTERM) inside one long exact evaluation ends the piece as interrupted.
  try {
    draw_piece(claim, o, begin, end, rng, count, piece);
  } catch (const Stopped&) {
    piece.interrupted = true;
  }
  return piece;
}



Verdict verify_random(const Claim& claim, const VerifyOptions& o) {
  return baseline_verdict(claim, o, {baseline_piece(claim, o, 0, baseline_points(claim, o.budget))});
}

std::optional<bool> baseline_refutes(const std::vector<BaselinePiece>& pieces) {
  for (const BaselinePiece& piece : pieces) {  // in baseline_verdict's order
    if (piece.interrupted) return std::nullopt;
    if (piece.violated) return true;
  }
  return false;
}

namespace {

// The sampled evidence per degree, from the pieces' counts: exact instances where every
// point with the hypothesis was decided, no counterexample where some were not, nothing
// where none held; a claim's argument covers every degree.
std::vector<DegreeVerdict> sampled_degrees(const Claim& claim, const std::vector<BaselinePiece>& pieces) {
  std::vector<BaselinePiece::DegreeCount> counts;
  for (const BaselinePiece& piece : pieces)
    for (const auto& c : piece.by_degree) {
      auto it = std::lower_bound(counts.begin(), counts.end(), c.n, [](const auto& d, long m) { return d.n < m; });
      if (it == counts.end() || it->n != c.n) it = counts.insert(it, {c.n, 0, 0});
      it->held += c.held, it->decided += c.decided;
    }
  std::vector<DegreeVerdict> out;
  for (const auto& c : counts) {
    DegreeVerdict d;
    d.n = c.n;
    d.instances = c.decided;
    if (c.held == 0) {
      d.verdict = Outcome::inconclusive;
    } else {
      d.verdict = Outcome::confirmed;
      d.strength = claim.proof ? (claim.proof_computed ? Strength::proved : Strength::argued)
                   : c.decided < c.held ? Strength::no_counterexample
                                        : Strength::exact_instances;
    }
    out.push_back(d);
  }
  return out;
}

}  // namespace

void refute_degree(const Claim& claim, Verdict& v) {
  const std::optional<std::size_t> degree = degree_parameter(claim);
  if (!degree || !v.certificate) return;
  const long n = v.certificate->point[*degree].get_num().get_si();
  auto it = std::lower_bound(v.degrees.begin(), v.degrees.end(), n, [](const DegreeVerdict& d, long m) { return d.n < m; });
  if (it == v.degrees.end() || it->n != n) it = v.degrees.insert(it, DegreeVerdict{});
  *it = DegreeVerdict{n, Outcome::refuted, Strength::none, "", 0, "", 0, v.certificate->recheck};
}

Verdict baseline_verdict(const Claim& claim, const VerifyOptions& o, const std::vector<BaselinePiece>& pieces) {
  Verdict v;
  v.id = claim.id;
  v.seed = o.seed;
  v.budget = o.budget;
  std::string undecided_reason;
  const bool one_point = is_one_point(claim.parameters);
  long hypothesis_undecided = 0;
  for (const BaselinePiece& piece : pieces) {
    if (piece.interrupted) {
      v.verdict = Outcome::inconclusive;
      v.strength = Strength::none;
      v.interrupted = true;
      v.reason = "interrupted after " + std::to_string(piece.begin + piece.instances) + " of " + std::to_string(o.budget) +
                 " exact points; no certificate yet";
      return v;
    }
    v.instances += piece.instances;
    if (!v.representative) v.representative = piece.first_drawn;
    if (piece.first_decided && v.decided == 0) v.representative = piece.first_decided;
    v.hypothesis_held += piece.hypothesis_held;
    v.decided += piece.decided;
    hypothesis_undecided += piece.hypothesis_undecided;
    if (undecided_reason.empty()) undecided_reason = piece.undecided_reason;
    if (piece.violated) {
      const Point& p = *piece.violated;
      v.verdict = Outcome::refuted;
      v.found = certificate_at(claim, p);  // evaluated again: a piece sends its point only
      v.certificate = certificate_at(claim, shrink(claim, p));
      v.reason = v.certificate->evaluation.detail;
      if (degree_parameter(claim)) v.degrees = sampled_degrees(claim, pieces), refute_degree(claim, v);
      return v;
    }
  }
  if (degree_parameter(claim)) v.degrees = sampled_degrees(claim, pieces);
  if (claim.proof) {
    v.verdict = Outcome::confirmed;
    // Only a proof a program checked is "proved"; an argument in words is "argued" (the
    // sampled points checked it, exactly, but no decision procedure did).
    v.strength = claim.proof_computed ? Strength::proved : Strength::argued;
    v.reason = *claim.proof;
  } else if (one_point && v.hypothesis_held == 0 && hypothesis_undecided == 0) {
    v.verdict = Outcome::confirmed;
    v.strength = Strength::proved;
    v.reason = "vacuously: the parameter space is one point, and the hypothesis is false there, decided exactly";
  } else if (v.decided == 0) {
    v.verdict = Outcome::inconclusive;
    const std::string drawn = one_point ? "the space's only point" : "the " + std::to_string(v.instances) + " points drawn";
    if (v.hypothesis_held > 0)
      v.reason = "the conclusion was decided at none of " + drawn + ": " + undecided_reason;
    else if (hypothesis_undecided == 0)
      v.reason = "the hypothesis held at none of " + drawn;
    else
      v.reason = "no point was decided: the hypothesis was undecided at " + std::to_string(hypothesis_undecided) +
                 " of " + drawn + " (" + undecided_reason + ") and false at the rest";
  } else if (one_point) {
    // An exact evaluation of the whole (one-point) space: an exact finite computation.
    v.verdict = Outcome::confirmed;
    v.strength = Strength::proved;
    v.reason = "the parameter space is one point, and the claim holds there, decided exactly";
  } else if (v.decided < v.hypothesis_held) {
    v.verdict = Outcome::confirmed;
    v.strength = Strength::no_counterexample;
    v.reason = "no counterexample in " + std::to_string(v.instances) + " points drawn; " +
               std::to_string(v.hypothesis_held - v.decided) + " undecided: " + undecided_reason;
  } else {
    v.verdict = Outcome::confirmed;
    v.strength = Strength::exact_instances;
    v.reason = "the conclusion held, decided exactly, at all " + std::to_string(v.decided) +
               " points where the hypothesis held (of " + std::to_string(v.instances) + " drawn)";
  }
  return v;
}

}  // namespace stabgeom::proofs
