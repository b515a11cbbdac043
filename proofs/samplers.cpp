#include "proofs/samplers.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>

#include "geom/error.hpp"
#include "proofs/certify.hpp"
#include "proofs/splitmix.hpp"

namespace stabgeom::proofs::formula {
namespace {

using B = BuiltinId;
using K = Node::Kind;

// splitmix64 (proofs/splitmix.hpp), as the random baseline: the same numbers on every platform.
using Rng = SplitMix;

// A word from a point's exact values: a boundary's randomness, so that projecting the same
// point twice gives the same point.
std::uint64_t hash_of(const Point& p) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (const Q& q : p.values)
    for (unsigned char c : stabgeom::to_string(q) + ";") h = (h ^ c) * 0x100000001b3ULL;
  return h;
}

bool continuous(const Parameter& p) { return !p.integer && p.lo < p.hi; }

// A parameter's value at u of its range, as a short exact rational.
Q value_at(const Parameter& p, double u) { return p.lo == p.hi ? p.lo : rational_near(p, parameter_at(p, u)); }

std::vector<Q> base_point(const SamplingGoal& g) {
  std::vector<Q> v;
  for (const Parameter& p : g.parameters) v.push_back(value_at(p, 0.5));
  return v;
}

// The polynomial's coefficients at a point (ascending, trimmed), or nullopt where it is not
// defined there.
std::optional<std::vector<Q>> coefficients_at(const SamplingGoal& g, const Node& poly, const std::vector<Q>& point) {
  try {
    Exact x(*g.scope, *g.plane, *g.instance, point);
    return x.polynomial(poly);
  } catch (const Error&) {
  } catch (const Undecided&) {
  }
  return std::nullopt;
}

std::optional<Q> scalar_at(const SamplingGoal& g, const Node& n, const std::vector<Q>& point) {
  try {
    Exact x(*g.scope, *g.plane, *g.instance, point);
    return x.exact_scalar(n);
  } catch (const Error&) {
  }
  return std::nullopt;
}

// Whether the goal's formulas are defined at a point: a projection that makes one of its
// polynomials vanish identically (V(0) = 0 where V = a1) is no point of the claim.
bool defined_at(const SamplingGoal& g, const std::vector<Q>& point) {
  try {
    Exact x(*g.scope, *g.plane, *g.instance, point);
    for (const Node* h : g.hypotheses)
      if (x.truth(*h) == Truth::no) return true;  // the rest need not be defined
    if (g.conclusion) x.truth(*g.conclusion);
    return true;
  } catch (const Error&) {
  } catch (const Undecided&) {
    return true;
  }
  return false;
}

// A coefficient that is one parameter: coefficient = scale * value + offset.
struct Owned {
  std::size_t param = 0;
  Q scale, offset;
};

// How a polynomial's coefficients depend on the parameters, found by probing exactly at the
// box's centre and two more values of each parameter.
struct Shape {
  const Node* poly = nullptr;
  int degree = 0;
  Q leading;                   // at the box's centre
  bool leading_fixed = false;  // by no parameter
  std::optional<Owned> leading_owned;
  std::vector<std::optional<Owned>> owned;  // per k < degree
  // The plane's coordinates, for "not region_empty(P)": free, no parameter's.
  std::vector<bool> free;
  bool settable(int k) const { return owned[k].has_value() || (k < static_cast<int>(free.size()) && free[k]); }
  // Drawable from roots: every lower coefficient owned (or free), the leading one fixed or owned.
  bool all_owned() const {
    if (!leading_fixed && !leading_owned) return false;
    for (int k = 0; k < degree; ++k)
      if (!settable(k)) return false;
    return true;
  }
  std::size_t owned_count() const {
    return static_cast<std::size_t>(std::count_if(owned.begin(), owned.end(), [](const auto& o) { return o.has_value(); })) +
           (leading_owned ? 1 : 0);
  }
  // The leading coefficient at a point.
  Q leading_at(const std::vector<Q>& point) const {
    return leading_owned ? leading_owned->scale * point[leading_owned->param] + leading_owned->offset : leading;
  }
};

std::optional<Shape> shape_of(const SamplingGoal& g, const Node& poly) {
  const std::vector<Q> base = base_point(g);
  const auto c0 = coefficients_at(g, poly, base);
  if (!c0 || c0->size() < 2) return std::nullopt;
  Shape s;
  s.poly = &poly;
  s.degree = static_cast<int>(c0->size()) - 1;
  s.owned.resize(s.degree);
  std::vector<int> changed(c0->size() + 8, 0);
  std::vector<std::optional<Owned>> candidate(s.degree + 1);
  for (std::size_t i = 0; i < g.parameters.size(); ++i) {
    const Parameter& par = g.parameters[i];
    if (!continuous(par)) continue;
    const Q v0 = base[i], v1 = value_at(par, 0.3), v2 = value_at(par, 0.7);
    if (v1 == v0 || v2 == v0 || v1 == v2) continue;
    std::vector<Q> p1 = base, p2 = base;
    p1[i] = v1, p2[i] = v2;
    auto c1 = coefficients_at(g, poly, p1), c2 = coefficients_at(g, poly, p2);
    if (!c1 || !c2) return std::nullopt;
    const std::size_t size = std::max({c0->size(), c1->size(), c2->size()});
    if (size > changed.size()) return std::nullopt;
    auto at = [](const std::vector<Q>& c, std::size_t k) { return k < c.size() ? c[k] : Q(0); };
    std::vector<std::size_t> moved;
    for (std::size_t k = 0; k < size; ++k)
      if (at(*c1, k) != at(*c0, k) || at(*c2, k) != at(*c0, k)) moved.push_back(k), ++changed[k];
    if (moved.size() != 1 || moved[0] > static_cast<std::size_t>(s.degree)) continue;
    const std::size_t k = moved[0];
    const Q s1 = (at(*c1, k) - at(*c0, k)) / (v1 - v0), s2 = (at(*c2, k) - at(*c0, k)) / (v2 - v0);
    if (s1 == s2 && s1 != 0) candidate[k] = Owned{i, s1, at(*c0, k) - s1 * v0};
  }
  for (int k = 0; k < s.degree; ++k)
    if (changed[k] == 1 && candidate[k]) s.owned[k] = candidate[k];
  s.leading = c0->back();
  s.leading_fixed = changed[s.degree] == 0 && s.leading != 0;
  if (changed[s.degree] == 1) s.leading_owned = candidate[s.degree];
  return s;
}

// The stability atoms in a formula: calls of stable, shifted_stable, sector_stable and
// schur_stable; `positive_only` keeps to those that conjunctions assert (not under not, or,
// implies, iff). Bodies of all() and any() are skipped: they see a sum's index.
void stability_atoms(const Node& n, bool positive_only, std::vector<const Node*>& out) {
  switch (n.kind) {
    case K::logic_and:
      for (const Node& a : n.args) stability_atoms(a, positive_only, out);
      return;
    case K::logic_not:
      // "not region_empty(P)" (Hurwitz): some point of the plane makes P stable.
      if (positive_only && n.args.size() == 1 && n.args[0].kind == K::call && n.args[0].builtin == B::region_empty &&
          !n.args[0].args.empty() && !gamma_argument(n.args[0]))
        out.push_back(&n.args[0]);
      if (!positive_only)
        for (const Node& a : n.args) stability_atoms(a, positive_only, out);
      return;
    case K::logic_or: case K::implies: case K::iff:
      if (!positive_only)
        for (const Node& a : n.args) stability_atoms(a, positive_only, out);
      return;
    case K::call:
      if (n.builtin == B::stable || n.builtin == B::shifted_stable || n.builtin == B::sector_stable ||
          n.builtin == B::schur_stable)
        if (!n.args.empty()) out.push_back(&n);
      return;
    default: return;
  }
}

// The pairs (l, r) of comparisons l REL r, outside all() and any().
void comparisons(const Node& n, std::vector<std::pair<const Node*, const Node*>>& out) {
  switch (n.kind) {
    case K::chain:
      for (std::size_t i = 0; i + 1 < n.args.size(); ++i) out.emplace_back(&n.args[i], &n.args[i + 1]);
      return;
    case K::logic_and: case K::logic_not: case K::logic_or: case K::implies: case K::iff:
      for (const Node& a : n.args) comparisons(a, out);
      return;
    default: return;
  }
}

// ---- Hurwitz polynomials from their roots ----

// A monic Hurwitz polynomial of degree n (ascending coefficients): real roots and complex
// pairs, their real parts log-uniform in [e^-2, e^2], the pairs' angles uniform.
std::vector<double> monic_hurwitz(int n, Rng& rng) {
  std::vector<double> c = {1.0};
  auto times = [&](const std::vector<double>& f) {
    std::vector<double> r(c.size() + f.size() - 1, 0.0);
    for (std::size_t i = 0; i < c.size(); ++i)
      for (std::size_t j = 0; j < f.size(); ++j) r[i + j] += c[i] * f[j];
    c = std::move(r);
  };
  const int pairs = static_cast<int>(rng.next() % static_cast<std::uint64_t>(n / 2 + 1));
  for (int k = 0; k < pairs; ++k) {
    const double alpha = std::exp(4 * rng.uniform() - 2), beta = alpha * std::tan(1.5 * rng.uniform());
    times({alpha * alpha + beta * beta, 2 * alpha, 1.0});
  }
  for (int k = 0; k < n - 2 * pairs; ++k) times({std::exp(4 * rng.uniform() - 2), 1.0});
  return c;
}

// The floating Routh test: all roots in Re s < 0 as far as doubles tell (a sampler's filter,
// never a decision).
bool routh_stable(std::vector<double> c) {
  while (!c.empty() && c.back() == 0) c.pop_back();
  if (c.size() < 2) return !c.empty();
  const double sign = c.back() > 0 ? 1 : -1;
  for (double& x : c) x *= sign;
  for (double x : c)
    if (!(x > 0)) return false;
  // Rows of the Routh array, from the highest power down.
  const int n = static_cast<int>(c.size()) - 1;
  std::vector<double> r0, r1;
  for (int k = n; k >= 0; k -= 2) r0.push_back(c[k]);
  for (int k = n - 1; k >= 0; k -= 2) r1.push_back(c[k]);
  for (int row = 0; row < n; ++row) {
    if (r1.empty()) return false;
    if (!(r1[0] > 0)) return false;
    std::vector<double> r2;
    for (std::size_t j = 0; j + 1 < r0.size(); ++j) r2.push_back(r0[j + 1] - r0[0] * (j + 1 < r1.size() ? r1[j + 1] : 0.0) / r1[0]);
    r0 = std::move(r1), r1 = std::move(r2);
    if (r1.empty()) return row + 1 == n;
  }
  return true;
}

// The coefficient range [L, H] that a parameter's range gives an owned coefficient.
std::pair<double, double> coefficient_range(const Owned& o, const Parameter& p) {
  const double a = to_double(o.scale * p.lo + o.offset), b = to_double(o.scale * p.hi + o.offset);
  return {std::min(a, b), std::max(a, b)};
}

// Sets the parameters of a shape whose lower coefficients are all owned to those of
// leading * m(lambda s) / lambda^n for a drawn monic Hurwitz m and a lambda that puts every
// coefficient in its range; false where no lambda does (after a few draws).
bool draw_shape(const Shape& s, const std::vector<Parameter>& params, Rng& rng, std::vector<Q>& point,
                std::vector<bool>& assigned) {
  // An owned leading coefficient keeps the value it was drawn with (the scale is free).
  const double lead = to_double(s.leading_at(point));
  if (lead == 0) return false;
  if (s.leading_owned) assigned[s.leading_owned->param] = true;
  for (int attempt = 0; attempt < 8; ++attempt) {
    const std::vector<double> m = monic_hurwitz(s.degree, rng);
    double lo = -HUGE_VAL, hi = HUGE_VAL;  // log lambda
    bool ok = true;
    for (int k = 0; k < s.degree && ok; ++k) {
      if (!s.owned[k]) continue;  // a plane coordinate: any value
      const auto [L, H] = coefficient_range(*s.owned[k], params[s.owned[k]->param]);
      const double t = lead * m[k], e = s.degree - k;
      // t lambda^e in [L, H]
      const double top = t > 0 ? H / t : L / t, bottom = t > 0 ? L / t : H / t;
      if (!(top > 0)) {
        ok = false;
        break;
      }
      hi = std::min(hi, std::log(top) / e);
      if (bottom > 0) lo = std::max(lo, std::log(bottom) / e);
    }
    if (!ok || !(lo <= hi)) continue;
    if (!std::isfinite(lo)) lo = hi - 4;
    const double log_lambda = lo + (hi - lo) * rng.uniform();
    for (int k = 0; k < s.degree; ++k) {
      if (!s.owned[k]) continue;
      const Owned& o = *s.owned[k];
      const double target = lead * m[k] * std::exp(log_lambda * (s.degree - k));
      point[o.param] = rational_near(params[o.param], to_double((Q(target) - o.offset) / o.scale), 20);
      assigned[o.param] = true;
    }
    return true;
  }
  return false;
}

// A shape some of whose parameters are set already: its other owned coefficients taken from
// an earlier stable polynomial that agrees with it where it is set, each moved by a random
// factor while the floating Routh test holds.
void follow_shape(const Shape& s, const std::vector<std::vector<double>>& earlier, const std::vector<Parameter>& params,
                  Rng& rng, const SamplingGoal& g, std::vector<Q>& point, std::vector<bool>& assigned) {
  const auto now = coefficients_at(g, *s.poly, point);
  if (!now || static_cast<int>(now->size()) != s.degree + 1) return;
  for (const std::vector<double>& e : earlier) {
    if (e.size() != now->size()) continue;
    bool agrees = std::fabs(e.back() - to_double(now->back())) <= 1e-12 * std::fabs(e.back());
    for (int k = 0; k < s.degree && agrees; ++k)
      if (!s.owned[k] || assigned[s.owned[k]->param])
        agrees = std::fabs(e[k] - to_double((*now)[k])) <= 1e-9 * (1 + std::fabs(e[k]));
    if (!agrees) continue;
    std::vector<double> target = e;
    for (double delta = 0.5; delta > 1e-3; delta /= 4) {
      std::vector<double> moved = e;
      for (int k = 0; k < s.degree; ++k)
        if (s.owned[k] && !assigned[s.owned[k]->param]) moved[k] *= std::exp(delta * (2 * rng.uniform() - 1));
      if (routh_stable(moved)) {
        target = moved;
        break;
      }
    }
    for (int k = 0; k < s.degree; ++k) {
      if (!s.owned[k] || assigned[s.owned[k]->param]) continue;
      const Owned& o = *s.owned[k];
      point[o.param] = rational_near(params[o.param], to_double((Q(target[k]) - o.offset) / o.scale), 20);
      assigned[o.param] = true;
    }
    return;
  }
}

std::vector<double> as_doubles(const std::vector<Q>& c) {
  std::vector<double> d;
  for (const Q& q : c) d.push_back(to_double(q));
  return d;
}

// ---- Roots on the edge of Γ ----

struct Complex {
  Q re, im;
};
Complex times(const Complex& a, const Complex& b) { return {a.re * b.re - a.im * b.im, a.re * b.im + a.im * b.re}; }

// A short positive rational, log-uniform in [e^-2, e^2].
Q positive_at(Rng& rng) {
  const double v = std::exp(4 * rng.uniform() - 2);
  return Q(std::max(1L, std::lround(v * 64)), 64);
}

// A point z on the edge of the atom's region, or nullopt (a parameter of Γ not exact).
std::optional<Complex> edge_point(const SamplingGoal& g, const Node& atom, const std::vector<Q>& point, Rng& rng) {
  const bool real = rng.next() % 4 == 0;
  switch (atom.builtin) {
    case B::stable:
      return real ? Complex{Q(0), Q(0)} : Complex{Q(0), positive_at(rng)};
    case B::shifted_stable: {
      const auto sigma = scalar_at(g, atom.args[1], point);
      if (!sigma) return std::nullopt;
      return Complex{-*sigma, real ? Q(0) : positive_at(rng)};
    }
    case B::sector_stable: {
      const auto mu = scalar_at(g, atom.args[1], point);
      if (!mu || *mu <= 0) return std::nullopt;
      if (real) return Complex{Q(0), Q(0)};
      const Q x = positive_at(rng);
      return Complex{-x, *mu * x};
    }
    case B::schur_stable: {
      if (real) return Complex{Q(rng.next() % 2 ? 1 : -1), Q(0)};
      const Q t = positive_at(rng), d = 1 + t * t;
      return Complex{(1 - t * t) / d, 2 * t / d};
    }
    default: return std::nullopt;
  }
}

// The point with the atom's polynomial given a root z, through one (real z) or two owned
// coefficients; nullopt where the solution leaves the box.
std::optional<Point> put_root(const SamplingGoal& g, const Shape& s, const Complex& z, const std::vector<Q>& point,
                              Rng& rng) {
  const auto c = coefficients_at(g, *s.poly, point);
  if (!c) return std::nullopt;
  std::vector<Complex> pw = {{Q(1), Q(0)}};
  for (std::size_t k = 1; k < c->size(); ++k) pw.push_back(times(pw.back(), z));
  Complex value{Q(0), Q(0)};
  for (std::size_t k = 0; k < c->size(); ++k) value.re += (*c)[k] * pw[k].re, value.im += (*c)[k] * pw[k].im;
  std::vector<int> owned;
  for (int k = 0; k < s.degree && k < static_cast<int>(c->size()); ++k)
    if (s.owned[k]) owned.push_back(k);
  if (owned.empty()) return std::nullopt;
  auto set = [&](std::vector<Q>& p, int k, const Q& coefficient) {
    const Owned& o = *s.owned[k];
    const Q v = (coefficient - o.offset) / o.scale;
    const Parameter& par = g.parameters[o.param];
    if (v < par.lo || v > par.hi) return false;
    p[o.param] = v;
    return true;
  };
  std::vector<Q> p = point;
  if (z.im == 0) {
    for (int tries = 0; tries < 4; ++tries) {
      const int k = owned[rng.next() % owned.size()];
      if (pw[k].re == 0) continue;
      // c_k z^k = -(value - c_k z^k)
      const Q ck = -(value.re - (*c)[k] * pw[k].re) / pw[k].re;
      if (set(p, k, ck)) return Point{p};
      p = point;
    }
    return std::nullopt;
  }
  for (int tries = 0; tries < 6; ++tries) {
    const int a = owned[rng.next() % owned.size()], b = owned[rng.next() % owned.size()];
    if (a == b) continue;
    const Q det = pw[a].re * pw[b].im - pw[b].re * pw[a].im;
    if (det == 0) continue;
    // The rest of P(z) without c_a z^a and c_b z^b, then Cramer's rule.
    const Q rr = value.re - (*c)[a] * pw[a].re - (*c)[b] * pw[b].re;
    const Q ri = value.im - (*c)[a] * pw[a].im - (*c)[b] * pw[b].im;
    const Q ca = (-rr * pw[b].im + ri * pw[b].re) / det, cb = (-ri * pw[a].re + rr * pw[a].im) / det;
    if (set(p, a, ca) && set(p, b, cb)) return Point{p};
    p = point;
  }
  return std::nullopt;
}

}  // namespace

std::vector<Sampler> hypothesis_samplers(const SamplingGoal& g) {
  // Only a hypothesis of stability calls for it; the first polynomial drawn is the drawable
  // one with the most parameters among the hypotheses' and the conclusion's stability
  // atoms (hypotheses first on ties): in Hermite-Biehler's form the conclusion's P carries
  // the hypotheses' U and V. The hypotheses' other polynomials follow it.
  std::vector<const Node*> in_hypotheses, in_conclusion;
  for (const Node* h : g.hypotheses) stability_atoms(*h, true, in_hypotheses);
  if (in_hypotheses.empty()) return {};
  if (g.conclusion) stability_atoms(*g.conclusion, false, in_conclusion);
  auto shapes_of = [&](const std::vector<const Node*>& atoms) {
    std::vector<Shape> out;
    for (const Node* a : atoms) {
      const bool region = a->builtin == B::region_empty;
      if (a->builtin != B::stable && !(region && g.plane->axes && !g.plane->section)) continue;
      auto s = shape_of(g, a->args[0]);
      if (!s || s->owned_count() == 0) continue;
      if (region) {  // the plane's coordinates are free; the region is P's plane's
        s->free.assign(static_cast<std::size_t>(s->degree) + 1, false);
        for (const int k : {g.plane->axes->first, g.plane->axes->second})
          if (k < s->degree) s->free[static_cast<std::size_t>(k)] = true, s->owned[static_cast<std::size_t>(k)].reset();
      }
      out.push_back(*s);
    }
    return out;
  };
  std::vector<Shape> followers = shapes_of(in_hypotheses);
  const std::vector<Shape> concluded = shapes_of(in_conclusion);
  std::optional<Shape> first;
  std::size_t first_at = followers.size();
  for (std::size_t i = 0; i < followers.size() + concluded.size(); ++i) {
    const Shape& s = i < followers.size() ? followers[i] : concluded[i - followers.size()];
    if (s.all_owned() && (!first || s.owned_count() > first->owned_count())) first = s, first_at = i;
  }
  if (!first) return {};
  if (first_at < followers.size()) followers.erase(followers.begin() + static_cast<std::ptrdiff_t>(first_at));
  std::vector<Shape> shapes = {*first};
  shapes.insert(shapes.end(), followers.begin(), followers.end());
  std::string name;
  for (const Shape& s : shapes) name += (name.empty() ? "" : ", ") + std::string("stable(") + print(*s.poly) + ")";
  name += " drawn from roots";
  SamplingGoal goal = g;
  auto draw = [goal, shapes](const Point& start, std::uint64_t word) -> std::optional<Point> {
    Rng rng{word};
    std::vector<Q> point = start.values;
    std::vector<bool> assigned(point.size(), false);
    std::vector<std::vector<double>> drawn;
    for (const Shape& s : shapes) {
      bool any = false;
      for (const auto& o : s.owned) any = any || (o && assigned[o->param]);
      any = any || (s.leading_owned && assigned[s.leading_owned->param]);
      if (!any && s.all_owned()) {
        if (!draw_shape(s, goal.parameters, rng, point, assigned)) return std::nullopt;
      } else {
        follow_shape(s, drawn, goal.parameters, rng, goal, point, assigned);
      }
      if (const auto c = coefficients_at(goal, *s.poly, point)) drawn.push_back(as_doubles(*c));
    }
    return Point{point};
  };
  return {Sampler{name, draw}};
}

std::vector<Boundary> atom_boundaries(const SamplingGoal& g) {
  std::vector<Boundary> out;
  std::vector<const Node*> formulas = g.hypotheses;
  if (g.conclusion) formulas.push_back(g.conclusion);
  const std::vector<Q> base = base_point(g);

  // (1) l = r, solved for a parameter in which l - r is affine.
  std::vector<std::pair<const Node*, const Node*>> pairs;
  for (const Node* f : formulas) comparisons(*f, pairs);
  for (const auto& [l, r] : pairs) {
    for (std::size_t i = 0; i < g.parameters.size() && out.size() < kMaxBoundaries; ++i) {
      const Parameter& par = g.parameters[i];
      if (!continuous(par)) continue;
      const SamplingGoal goal = g;
      const Node *left = l, *right = r;
      // l - r at the point with parameter i set to v.
      auto difference = [goal, left, right, i](std::vector<Q> p, const Q& v) -> std::optional<Q> {
        p[i] = v;
        const auto a = scalar_at(goal, *left, p), b = scalar_at(goal, *right, p);
        if (!a || !b) return std::nullopt;
        return *a - *b;
      };
      const Q h = (par.hi - par.lo) / 16;
      auto project = [goal, difference, par, i, h](const Point& at) -> std::optional<Point> {
        const Q v0 = at[i], v1 = v0 + h <= par.hi ? Q(v0 + h) : Q(v0 - h), v2 = 2 * v1 - v0;
        const auto f0 = difference(at.values, v0), f1 = difference(at.values, v1), f2 = difference(at.values, v2);
        if (!f0 || !f1 || !f2 || *f1 == *f0 || *f2 - 2 * *f1 + *f0 != 0) return std::nullopt;
        const Q v = v0 - *f0 * (v1 - v0) / (*f1 - *f0);
        if (v < par.lo || v > par.hi) return std::nullopt;
        Point p = at;
        p.values[i] = v;
        if (!defined_at(goal, p.values)) return std::nullopt;
        return p;
      };
      // Kept where l - r moves with the parameter, affinely, at the box's centre.
      const Q v1 = base[i] + h <= par.hi ? Q(base[i] + h) : Q(base[i] - h), v2 = 2 * v1 - base[i];
      const auto f0 = difference(base, base[i]), f1 = difference(base, v1), f2 = difference(base, v2);
      if (f0 && f1 && f2 && *f0 != *f1 && *f2 - 2 * *f1 + *f0 == 0)
        out.push_back({print(*l) + " = " + print(*r) + " (solved for " + par.name + ")", project});
    }
  }

  // (2) A root on the edge of each stability atom's region.
  std::vector<const Node*> atoms;
  for (const Node* f : formulas) stability_atoms(*f, false, atoms);
  for (const Node* atom : atoms) {
    if (out.size() >= kMaxBoundaries) break;
    const auto s = shape_of(g, atom->args[0]);
    if (!s || s->owned_count() == 0) continue;
    const SamplingGoal goal = g;
    const Shape shape = *s;
    auto project = [goal, shape, atom](const Point& at) -> std::optional<Point> {
      Rng rng{hash_of(at)};
      for (int tries = 0; tries < 4; ++tries) {
        const auto z = edge_point(goal, *atom, at.values, rng);
        if (!z) return std::nullopt;
        if (auto p = put_root(goal, shape, *z, at.values, rng); p && defined_at(goal, p->values)) return p;
      }
      return std::nullopt;
    };
    out.push_back({"a root of " + print(atom->args[0]) + " on the edge of the region of " + print(*atom), project});
  }
  return out;
}

}  // namespace stabgeom::proofs::formula
