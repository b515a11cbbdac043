#include "geom/region_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>

#include "geom/roots.hpp"

namespace stabgeom::geom {
namespace {

using Kind = BoundaryItem::Kind;

// x' and y' of the D-curve up to the positive factor 1/d^2.
struct Tangent {
  Polynomial gx, gy;
  explicit Tangent(const DDecomposition& dd) { std::tie(gx, gy) = curve_velocity(dd); }
  PointQ at(const Q& x) const { return {gx.evaluate(x), gy.evaluate(x)}; }
};

Q cross(const PointQ& a, const PointQ& b) { return a.first * b.second - a.second * b.first; }
Q dot(const PointQ& a, const PointQ& b) { return a.first * b.first + a.second * b.second; }

// A closed rational interval, for certified evaluation where no polynomial is known.
struct Interval {
  Q lo, hi;
};
Interval operator+(const Interval& a, const Interval& b) { return {a.lo + b.lo, a.hi + b.hi}; }
Interval operator-(const Interval& a, const Interval& b) { return {a.lo - b.hi, a.hi - b.lo}; }
Interval operator*(const Interval& a, const Interval& b) {
  const Q c[] = {a.lo * b.lo, a.lo * b.hi, a.hi * b.lo, a.hi * b.hi};
  return {*std::min_element(c, c + 4), *std::max_element(c, c + 4)};
}
Interval evaluate(const Polynomial& p, const Interval& x) {
  Interval v{Q(0), Q(0)};
  for (int k = p.degree(); k >= 0; --k) v = v * x + Interval{p[k], p[k]};
  return v;
}
// +1, -1, or 0 when the interval holds zero (undecided).
int certain_sign(const Interval& v) { return sgn(v.lo) > 0 ? 1 : sgn(v.hi) < 0 ? -1 : 0; }

// Callers pass gcds with a breakpoint's (non-zero) polynomial, never the zero polynomial.
bool holds_root(const Breakpoint& b, const Polynomial& g) { return has_root_in(g, b.lo, b.hi); }

// The exact sign of q at the breakpoint b (which has a polynomial): zero when b is a root
// of q; otherwise the sign on an isolating interval of b that q does not vanish on.
int sign_at(const Polynomial& q, Breakpoint b) {
  if (q.is_zero()) return 0;
  if (b.lo == b.hi) return q.sign_at(b.lo);
  if (holds_root(b, gcd(q, b.poly))) return 0;
  while (q.degree() > 0 && count_real_roots(q, b.lo, b.hi) > 0) {
    const Q m = (b.lo + b.hi) / 2;
    if (b.poly.sign_at(m) == 0) return q.sign_at(m);
    if (count_real_roots(b.poly, b.lo, m) > 0) b.hi = m;
    else b.lo = m;
  }
  return q.sign_at((b.lo + b.hi) / 2);
}

// The direction of the walk at the start or the end of an item, as polynomials (for a
// piece) or a constant (for a line); the piece's breakpoint there.
struct End {
  bool known = false;
  bool on_piece = false;
  int piece = -1, brk = -1;
  int orientation = 1;  // -1 when the piece is walked backward
  PointQ dir;           // for lines
};

// A piece's end at x -> infinity, where the curve has a finite limit (along a circle Γ,
// say): the breakpoint index that stands for it.
constexpr int kAtInfinity = -2;

// Whether the D-curve has a finite limit point as x -> infinity.
bool finite_at_infinity(const DDecomposition& dd) {
  return dd.has_curve() && dd.n1.degree() <= dd.d.degree() && dd.n2.degree() <= dd.d.degree();
}

// The sign of p as x -> infinity.
int sign_at_infinity(const Polynomial& p) { return p.is_zero() ? 0 : sgn(p.leading()); }

End end_of(const BoundaryItem& it, const BoundaryStructure& b, bool at_start, bool finite_end) {
  End e;
  if (it.kind == Kind::piece) {
    const CurvePiece& p = b.pieces[static_cast<std::size_t>(it.piece)];
    e.on_piece = true;
    e.piece = it.piece;
    e.orientation = it.forward ? 1 : -1;
    // Forward: starts at lo_break, ends at hi_break; backward the other way round.
    e.brk = (at_start == it.forward) ? p.lo_break : p.hi_break;
    e.known = e.brk >= 0;
    if (e.brk < 0 && finite_end) e.known = true, e.brk = kAtInfinity;
  } else if (it.kind == Kind::line) {
    e.known = true;
    e.dir = {it.to.first - it.from.first, it.to.second - it.from.second};
  }
  return e;
}

// The sign of cross(u, v) and of dot(u, v) at a corner, with u the incoming direction and
// v the outgoing one; {0, 0} with decided == false when it cannot be settled.
struct Turn {
  bool decided = false;
  int cross = 0, dot = 0;
};

Turn turn_at(const End& in, const End& out, const BoundaryStructure& b, const Tangent& tg) {
  Turn t;
  if (!in.known || !out.known) return t;
  if (!in.on_piece && !out.on_piece) {
    t.decided = true;
    t.cross = sgn(cross(in.dir, out.dir));
    t.dot = sgn(dot(in.dir, out.dir));
    return t;
  }
  if (in.on_piece && out.on_piece) {
    if (in.brk == kAtInfinity || out.brk == kAtInfinity) return t;  // undecided
    const Breakpoint& bi = b.breaks[static_cast<std::size_t>(in.brk)];
    const Breakpoint& bo = b.breaks[static_cast<std::size_t>(out.brk)];
    if (in.brk == out.brk && in.orientation == out.orientation) {
      // The walk goes on through the breakpoint along the curve: straight on, unless the
      // tangent vanishes there to odd order (a cusp: the walk turns back).
      const Polynomial g = gcd(tg.gx, tg.gy);
      int order = 0;
      if (g.degree() > 0) {
        if (bi.poly.is_zero()) {
          if (count_real_roots(g, bi.lo == bi.hi ? Q(bi.lo - 1) : bi.lo, bi.hi) > 0) return t;  // undecided
        } else {
          for (Polynomial q = g; q.degree() > 0 && holds_root(bi, gcd(q, bi.poly)); q = q.derivative()) ++order;
        }
      }
      t.decided = true;
      t.cross = 0;
      t.dot = order % 2 == 0 ? 1 : -1;
      return t;
    }
    // Two branches meeting (a double point): certified intervals only.
    auto dir = [&](const Breakpoint& br, int orientation) {
      const Interval x{br.lo, br.hi};
      Interval u = evaluate(tg.gx, x), v = evaluate(tg.gy, x);
      if (orientation < 0) u = Interval{Q(0), Q(0)} - u, v = Interval{Q(0), Q(0)} - v;
      return std::pair{u, v};
    };
    const auto [ux, uy] = dir(bi, in.orientation);
    const auto [vx, vy] = dir(bo, out.orientation);
    const int c = certain_sign(ux * vy - uy * vx);
    if (c == 0) return t;
    t.decided = true;
    t.cross = c;
    t.dot = certain_sign(ux * vx + uy * vy);
    return t;
  }
  // A piece and a line: cross(T(x), L) is the polynomial gx L_y - gy L_x at the breakpoint.
  const End& pe = in.on_piece ? in : out;
  const End& le = in.on_piece ? out : in;
  const Polynomial c = le.dir.second * tg.gx - le.dir.first * tg.gy;  // cross(T, L)
  const Polynomial d = le.dir.first * tg.gx + le.dir.second * tg.gy;  // dot(T, L)
  int cs, ds;
  if (pe.brk == kAtInfinity) {
    // The tangent's direction in the limit: the signs of the leading coefficients, where
    // the limit direction is not along the line (cross(T, L) / |T| tends to a non-zero
    // limit only when c keeps the velocity's full degree); else undecided.
    if (c.degree() < std::max(tg.gx.degree(), tg.gy.degree())) return t;
    cs = sign_at_infinity(c);
    ds = sign_at_infinity(d);
  } else if (const Breakpoint& br = b.breaks[static_cast<std::size_t>(pe.brk)]; !br.poly.is_zero()) {
    cs = sign_at(c, br);
    ds = sign_at(d, br);
  } else {
    cs = certain_sign(evaluate(c, {br.lo, br.hi}));
    ds = certain_sign(evaluate(d, {br.lo, br.hi}));
    if (cs == 0) return t;
  }
  cs *= pe.orientation;
  ds *= pe.orientation;
  if (cs == 0 && ds == 0) return t;  // the tangent vanishes at the corner
  t.decided = true;
  // cross(in, out): with the piece incoming it is cross(T, L), else cross(L, T) = -cross(T, L).
  t.cross = in.on_piece ? cs : -cs;
  t.dot = ds;
  return t;
}

// ---- certificates ----

PointQ plus(const PointQ& a, const PointQ& b, const Q& s) { return {a.first + s * b.first, a.second + s * b.second}; }

// A rational approximation of the unit vector along v.
PointQ unit(const PointQ& v) {
  const double x = to_double(v.first), y = to_double(v.second), n = std::hypot(x, y);
  if (!(n > 0) || !std::isfinite(n)) return {Q(0), Q(0)};
  return {Q(x / n), Q(y / n)};
}

PointQ left_normal(const PointQ& v) { return {-v.second, v.first}; }

struct Probe {
  PointQ p, inward;  // a boundary point and the unit normal into the component
};

// The D-curve point at x with the normal on the left of the walk (forward: increasing x).
std::optional<Probe> curve_probe(const DDecomposition& dd, const Tangent& tg, const Q& x, bool forward) {
  const auto pt = dd.curve_point(x);
  if (!pt) return std::nullopt;
  PointQ t = unit(tg.at(x));
  if (!forward) t = {-t.first, -t.second};
  return Probe{*pt, left_normal(t)};
}

// Points of an item near its start (at_start) or its end, at "distance" s in (0, 1] of the
// item's range.
std::optional<Probe> probe(const BoundaryItem& it, const BoundaryStructure& b, const DDecomposition& dd,
                           const Tangent& tg, bool at_start, const Q& s) {
  if (it.kind == Kind::piece) {
    const CurvePiece& p = b.pieces[static_cast<std::size_t>(it.piece)];
    const Q hi = p.hi ? *p.hi : Q(p.lo + 1);
    const bool near_lo = at_start == it.forward;
    return curve_probe(dd, tg, near_lo ? Q(p.lo + s * (hi - p.lo)) : Q(hi - s * (hi - p.lo)), it.forward);
  }
  if (it.kind == Kind::line) {
    const PointQ d{it.to.first - it.from.first, it.to.second - it.from.second};
    const PointQ pt = at_start ? plus(it.from, d, s) : plus(it.to, d, -s);
    return Probe{pt, left_normal(unit(d))};
  }
  return std::nullopt;
}

// Offsets two boundary probes into the component and tests their midpoint; the offsets
// shrink geometrically, so points close to the boundary are tried too.
std::optional<NonConvexity> offset_certificate(const Section& s, const Probe& a, const Probe& c) {
  const double gap = std::hypot(to_double(a.p.first - c.p.first), to_double(a.p.second - c.p.second));
  if (!(gap > 0)) return std::nullopt;
  for (int j = 2; j <= 40; j += 2) {
    const Q delta(std::ldexp(gap, -j));
    if (auto cert = midpoint_certificate(s, plus(a.p, a.inward, delta), plus(c.p, c.inward, delta))) return cert;
  }
  return std::nullopt;
}

}  // namespace

std::optional<NonConvexity> midpoint_certificate(const Section& s, const PointQ& p, const PointQ& q) {
  if (!s.is_stable_at(p.first, p.second) || !s.is_stable_at(q.first, q.second)) return std::nullopt;
  const PointQ m{(p.first + q.first) / 2, (p.second + q.second) / 2};
  if (s.is_stable_at(m.first, m.second)) return std::nullopt;
  return NonConvexity{p, q, m, fraction(1, 2)};
}

ConvexityVerdict decide_convexity(const Section& section, const DDecomposition& dd, const RegionTopology& topology,
                                  const BoundaryStructure& b) {
  ConvexityVerdict v;
  v.strength = "exact";
  if (topology.never_stable || topology.empty) {
    v.convex = Truth::yes;
    v.reason = "the region is empty (the empty set is convex)";
    return v;
  }
  if (topology.components > 1) {
    v.convex = Truth::no;
    v.reason = std::to_string(topology.components) + " connected components (a convex set is connected)";
    return v;
  }
  if (!dd.has_curve()) {
    // Every boundary piece is a whole line, so each face is an intersection of half-planes.
    v.convex = Truth::yes;
    v.reason = "one component, bounded by whole lines only (a face of a line arrangement is convex)";
    return v;
  }
  if (b.unsupported) {
    v.strength = "undecided";
    v.reason = "no exact boundary structure: " + *b.unsupported;
    return v;
  }
  const ComponentBoundary& cb = b.components.front();
  const Tangent tg(dd);
  auto fail_at = [&](const std::string& why, const std::optional<PointQ>& where) {
    v.convex = Truth::no;
    v.reason = why;
    if (where) v.where = std::pair{to_double(where->first), to_double(where->second)};
  };
  if (cb.loops.size() > 1) {
    fail_at("the component has " + std::to_string(cb.loops.size() - 1) + " hole(s)", std::nullopt);
    return v;
  }
  if (cb.slit || cb.isolated_points > 0) {
    fail_at(cb.slit ? "a boundary arc runs into the component (a slit)" : "an isolated boundary point inside the component",
            std::nullopt);
    return v;
  }
  const std::vector<BoundaryItem>& loop = cb.loops.front();
  // Arcs.
  for (const BoundaryItem& it : loop) {
    if (it.kind != Kind::piece) continue;
    ++v.arcs;
    const CurvePiece& p = b.pieces[static_cast<std::size_t>(it.piece)];
    const int turn = it.forward ? p.curvature : -p.curvature;
    if (turn < 0 && !is_decided(v.convex)) {
      fail_at("the D-curve bends away from the region on x in (" + stabgeom::to_string(p.lo) + ", " +
                  (p.hi ? stabgeom::to_string(*p.hi) : std::string("inf")) + ")",
              dd.curve_point(p.mid));
      // Two points of the piece around its middle, pushed into the region.
      for (int k = 1; k <= 12 && !v.certificate; ++k) {
        const Q hi = p.hi ? *p.hi : Q(p.lo + 1);
        const Q h = (hi - p.lo) * fraction(1, 2) / (Z(1) << k);
        const auto a = curve_probe(dd, tg, Q(p.mid - h), it.forward), c = curve_probe(dd, tg, Q(p.mid + h), it.forward);
        if (a && c) v.certificate = offset_certificate(section, *a, *c);
      }
    }
  }
  // Corners, between consecutive items of the cyclic walk.
  for (std::size_t i = 0; i < loop.size(); ++i) {
    const BoundaryItem& a = loop[i];
    const BoundaryItem& c = loop[(i + 1) % loop.size()];
    if (a.kind == Kind::infinity || c.kind == Kind::infinity || loop.size() == 1) continue;
    ++v.corners;
    const bool finite_end = finite_at_infinity(dd);
    const Turn t = turn_at(end_of(a, b, false, finite_end), end_of(c, b, true, finite_end), b, tg);
    if (!t.decided) {
      ++v.undecided_corners;
      continue;
    }
    if (t.cross > 0 || (t.cross == 0 && t.dot > 0)) continue;
    if (is_decided(v.convex)) continue;
    const auto pa = probe(a, b, dd, tg, false, fraction(1, 1 << 20));
    fail_at(t.cross < 0 ? "a reflex corner of the boundary (the walk turns right)"
                        : "a cusp of the boundary (the walk turns back)",
            pa ? std::optional<PointQ>(pa->p) : std::nullopt);
    for (int k = 1; k <= 24 && !v.certificate; ++k) {
      const Q s = fraction(1, 1L << k);
      const auto x = probe(a, b, dd, tg, false, s), y = probe(c, b, dd, tg, true, s);
      if (x && y) v.certificate = offset_certificate(section, *x, *y);
    }
  }
  if (is_decided(v.convex)) return v;
  if (v.undecided_corners > 0) {
    v.strength = "undecided";
    v.reason = std::to_string(v.undecided_corners) + " of " + std::to_string(v.corners) +
               " corner(s) could not be decided exactly (tangential contact, or an irrational line)";
    return v;
  }
  v.convex = Truth::yes;
  v.reason = "one component without holes; all " + std::to_string(v.arcs) + " curve arc(s) bend towards it and all " +
             std::to_string(v.corners) + " corner(s) turn towards it (locally convex and connected, so convex)";
  return v;
}

namespace {

// Points of a piece at rational x from lo to hi, about `count` of them, spaced evenly in
// arc length along a coarse polyline.
std::vector<PointQ> sample_piece(const DDecomposition& dd, const CurvePiece& p, int count, bool forward) {
  const Q hi = p.hi ? *p.hi : Q(p.lo + 1);
  const int coarse = 32;
  std::vector<Q> xs;
  std::vector<double> len{0};
  std::optional<PointQ> prev;
  for (int k = 0; k <= coarse; ++k) {
    const Q x = p.lo + (hi - p.lo) * fraction(k, coarse);
    xs.push_back(x);
    const auto pt = dd.curve_point(x);
    if (k > 0) {
      const double dl = pt && prev ? std::hypot(to_double(pt->first - prev->first), to_double(pt->second - prev->second)) : 0;
      len.push_back(len.back() + dl);
    }
    prev = pt;
  }
  std::vector<PointQ> out;
  const int n = std::max(count, 2);
  for (int k = 0; k < n; ++k) {
    // The coarse segment holding arc length k / (n - 1), and a dyadic position inside it.
    const double target = len.back() * k / (n - 1);
    std::size_t j = 0;
    while (j + 2 < len.size() && len[j + 1] < target) ++j;
    const double seg = len[j + 1] - len[j];
    const double f = seg > 0 ? std::clamp((target - len[j]) / seg, 0.0, 1.0) : 0.0;
    const Q u(std::ldexp(std::round(std::ldexp(f, 20)), -20));
    const Q x = xs[j] + (xs[j + 1] - xs[j]) * u;
    if (const auto pt = dd.curve_point(x)) out.push_back(*pt);
  }
  if (!forward) std::reverse(out.begin(), out.end());
  return out;
}

}  // namespace

std::vector<std::optional<ComponentPolygon>> polygonal_region(const DDecomposition& dd, const BoundaryStructure& b,
                                                              const PolygonOptions& o) {
  std::vector<std::optional<ComponentPolygon>> out;
  int piece_items = 0, other_items = 0;
  for (const auto& cb : b.components)
    for (const auto& loop : cb.loops)
      for (const auto& it : loop) (it.kind == Kind::piece ? piece_items : other_items) += 1;
  const int per_piece = std::max(8, (o.vertices - 2 * other_items) / std::max(piece_items, 1));
  for (const ComponentBoundary& cb : b.components) {
    bool bounded = !cb.loops.empty() && !cb.loops.front().empty();
    for (const auto& loop : cb.loops)
      for (const auto& it : loop)
        if (it.kind == Kind::infinity) bounded = false;
    if (!bounded || b.unsupported) {
      out.emplace_back();
      continue;
    }
    ComponentPolygon poly;
    for (const auto& loop : cb.loops) {
      std::vector<PointQ> v;
      for (const BoundaryItem& it : loop) {
        if (it.kind == Kind::piece) {
          for (auto& pt : sample_piece(dd, b.pieces[static_cast<std::size_t>(it.piece)], per_piece, it.forward))
            v.push_back(std::move(pt));
        } else {
          if (it.kind == Kind::other) poly.on_boundary = false;
          v.push_back(it.from);
          v.push_back(it.to);
        }
      }
      v.erase(std::unique(v.begin(), v.end()), v.end());
      while (v.size() > 1 && v.front() == v.back()) v.pop_back();
      poly.loops.push_back(std::move(v));
    }
    // The shoelace formula, exact while the denominators stay small, else in doubles.
    Q area = 0;
    bool exact = true;
    double approx = 0;
    for (const auto& v : poly.loops)
      for (std::size_t i = 0; i < v.size(); ++i) {
        const PointQ& p = v[i];
        const PointQ& q = v[(i + 1) % v.size()];
        approx += (to_double(p.first) * to_double(q.second) - to_double(q.first) * to_double(p.second)) / 2;
        if (!exact) continue;
        area += (p.first * q.second - q.first * p.second) / 2;
        if (mpz_sizeinbase(area.get_den_mpz_t(), 2) > 4096) exact = false;
      }
    if (exact) poly.area = area;
    poly.area_approx = exact ? to_double(area) : approx;
    out.push_back(std::move(poly));
  }
  return out;
}

std::string locate_on_curve(const BoundaryStructure& b, AlgebraicNumber t) {
  if (b.pieces.empty()) return b.unsupported ? "undecided" : "outside";
  auto borders = [&](int piece) {
    if (piece < 0 || piece >= static_cast<int>(b.pieces.size())) return false;
    const CurvePiece& p = b.pieces[static_cast<std::size_t>(piece)];
    return p.left >= 0 || p.right >= 0;
  };
  for (int round = 0; round < 200; ++round) {
    // Inside one piece's rational range: that piece decides.
    for (std::size_t k = 0; k < b.pieces.size(); ++k) {
      const CurvePiece& p = b.pieces[k];
      if (p.lo <= t.lo && (!p.hi || t.hi <= *p.hi)) return borders(static_cast<int>(k)) ? "boundary" : "outside";
    }
    // The breakpoint itself: piece k - 1 ends there and piece k starts there.
    for (std::size_t k = 0; k < b.breaks.size(); ++k) {
      const Breakpoint& br = b.breaks[k];
      if (br.hi < t.lo || t.hi < br.lo) continue;
      bool same = false;
      if (br.poly.is_zero() || t.poly.is_zero()) {
        same = br.poly.is_zero() && t.poly.is_zero();  // a double point's own enclosure
      } else {
        const Breakpoint common{std::max(br.lo, t.lo), std::min(br.hi, t.hi), gcd(br.poly, t.poly)};
        same = common.lo <= common.hi && holds_root(common, common.poly) &&
               (common.lo < common.hi || common.poly.sign_at(common.lo) == 0);
      }
      if (same) return borders(static_cast<int>(k) - 1) || borders(static_cast<int>(k)) ? "boundary" : "outside";
    }
    // Neither yet: narrow t.
    if (t.poly.is_zero() || t.lo == t.hi) break;
    const Q m = (t.lo + t.hi) / 2;
    if (t.poly.sign_at(m) == 0) t.lo = t.hi = m;
    else if (count_real_roots(t.poly, t.lo, m) > 0) t.hi = m;
    else t.lo = m;
  }
  return "undecided";
}

}  // namespace stabgeom::geom
