#include "proofs/verify.hpp"

#include <algorithm>
#include <cmath>

#include "geom/error.hpp"
#include "proofs/certify.hpp"
#include "proofs/enum_names.hpp"
#include "proofs/recheck.hpp"

namespace stabgeom::proofs {
namespace {

// splitmix64: small, fast, and the same on every platform (unlike the distributions of
// <random>, whose algorithms the standard leaves open).
struct SplitMix {
  std::uint64_t state;
  std::uint64_t next() {
    std::uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }  // [0, 1)
};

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
  // A claim with boundary manifolds: a quarter of the draws moved onto one of them.
  if (!c.boundaries.empty()) {
    const std::uint64_t r = rng.next();
    if (r % 4 == 0)
      if (auto q = c.boundaries[(r / 4) % c.boundaries.size()].project(p)) return *q;
  }
  return p;
}

// How many numbers draw() takes from the generator: the same for every point of a claim.
std::uint64_t draws_per_point(const Claim& c) {
  std::uint64_t n = c.boundaries.empty() ? 0 : 1;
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

namespace {

// Lower is worse: refuted, inconclusive, then confirmed from the weakest strength up.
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

}  // namespace

std::vector<DegreeVerdict> degrees_of(const Verdict& v) {
  std::vector<DegreeVerdict> out;
  for (const auto& p : v.parts) {
    if (p.families.size() != 1) return {};
    const long n = p.families[0].second;
    if (out.empty() || out.back().n != n) {
      out.push_back({n, p.verdict, p.strength, p.backend, p.seconds});
    } else if (badness(p.verdict, p.strength) < badness(out.back().verdict, out.back().strength)) {
      out.back().verdict = p.verdict, out.back().strength = p.strength;
      out.back().backend = p.backend, out.back().seconds = p.seconds;
    }
  }
  return out;
}

std::string degree_summary(const Verdict& v) {
  const auto d = degrees_of(v);
  std::string out;
  for (std::size_t i = 0; i < d.size();) {
    std::size_t j = i;
    auto same = [&](const DegreeVerdict& a, const DegreeVerdict& b) {
      const bool proof = a.strength == Strength::proved;
      return a.verdict == b.verdict && a.strength == b.strength && (!proof || a.backend == b.backend) && b.n == a.n + 1;
    };
    while (j + 1 < d.size() && same(d[j], d[j + 1])) ++j;
    const std::string what = d[i].verdict == Outcome::confirmed ? std::string(to_string(d[i].strength))
                                                                 : std::string(to_string(d[i].verdict));
    const std::string ns = "n = " + std::to_string(d[i].n) + (j > i ? " … " + std::to_string(d[j].n) : "");
    const bool named = d[i].strength == Strength::proved && !d[i].backend.empty();
    out += (out.empty() ? "" : "; ") + what + " for " + ns + (named ? " (" + d[i].backend + ")" : "");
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

BaselinePiece baseline_piece(const Claim& claim, const VerifyOptions& o, long begin, long end) {
  BaselinePiece piece;
  piece.begin = begin;
  SplitMix rng{o.seed ^ fnv1a(claim.id)};
  // Past the points before this piece: splitmix64 adds a constant per number drawn.
  rng.state += static_cast<std::uint64_t>(begin) * draws_per_point(claim) * 0x9e3779b97f4a7c15ULL;
  for (long k = begin; k < end; ++k) {
    if (o.interrupt && o.interrupt->load()) {
      piece.interrupted = true;
      return piece;
    }
    const Point p = draw(claim, rng);
    ++piece.instances;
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
    if (e.conclusion == Truth::unknown) {
      if (piece.undecided_reason.empty()) piece.undecided_reason = e.detail;
      continue;
    }
    ++piece.decided;
    if (!piece.first_decided) piece.first_decided = p;
    if (e.conclusion == Truth::no) {
      piece.violated = p;
      return piece;
    }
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
      return v;
    }
  }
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
