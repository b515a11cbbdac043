// ExactRegion::boundary(): how the D-curve's pieces border the stable faces of the exact
// arrangement, and the boundary loops of each stable component. The arrangement itself is
// built in region_exact.cpp; both include CGAL's algebraic arrangement headers through
// geom/detail/arrangement.hpp, and nothing else does.
#include "geom/detail/cgal_refine.hpp"  // before any CGAL header: it specialises one of their templates

#include <CGAL/Arr_batched_point_location.h>

#include <algorithm>
#include <map>

#include "geom/curve.hpp"
#include "geom/detail/arrangement.hpp"
#include "geom/error.hpp"
#include "geom/region.hpp"
#include "geom/roots.hpp"

namespace stabgeom::geom {
namespace {

using namespace detail;

// ---- The D-curve's breakpoints ----

Integer scaled(const Q& c, const Z& l) { return to_cgal(c.get_num() * (l / c.get_den())); }

P1 to_integer_poly(const Polynomial& p) {
  const Z l = common_denominator({&p});
  std::vector<Integer> z;
  for (const Q& c : p.coefficients()) z.push_back(scaled(c, l));
  return P1(z.begin(), z.end());
}

// The x at which the curve meets the lines r0(x0) + k1 r1(x0) + k2 r2(x0) = 0 of a family
// (x0 a positive root of `at`): the resultant in x0 of r0(x0) d(x) + r1(x0) n1(x) +
// r2(x0) n2(x) and at(x0). Zero when the curve lies on such a line.
Polynomial family_crossings(const DDecomposition& dd, const SingularLines& f) {
  const int m = std::max({f.r0.degree(), f.r1.degree(), f.r2.degree(), 0});
  const Z l = common_denominator({&f.r0, &f.r1, &f.r2});
  std::vector<P1> coeffs;  // in x0 (outer), each a polynomial in x
  for (int k = 0; k <= m; ++k) {
    const Polynomial c = Q(f.r0[k] * l) * dd.d + Q(f.r1[k] * l) * dd.n1 + Q(f.r2[k] * l) * dd.n2;
    coeffs.push_back(c.is_zero() ? P1(0) : to_integer_poly(c));
  }
  std::vector<P1> at;
  const P1 a = to_integer_poly(f.at);
  for (int k = 0; k <= a.degree(); ++k) at.push_back(P1(a[k]));
  const P2 e(coeffs.begin(), coeffs.end()), g(at.begin(), at.end());
  return to_rational(CGAL::resultant(e, g));
}

bool holds_root(const Breakpoint& b, const Polynomial& g) { return has_root_in(g, b.lo, b.hi); }

// Halves the isolating interval of b (which has a defining polynomial).
void refine(Breakpoint& b) {
  if (b.lo == b.hi) return;
  const Q m = (b.lo + b.hi) / 2;
  if (b.poly.sign_at(m) == 0) b.lo = b.hi = m;
  else if (count_real_roots(b.poly, b.lo, m) > 0) b.hi = m;
  else b.lo = m;
}

// Sorted, pairwise disjoint (with gaps) breakpoints from possibly overlapping ones: two
// intervals that overlap either hold a common root (merged) or are refined apart; an
// enclosure without polynomial swallows what it overlaps.
std::vector<Breakpoint> disjoint(std::vector<Breakpoint> bs) {
  auto by_lo = [](const Breakpoint& a, const Breakpoint& b) { return a.lo < b.lo || (a.lo == b.lo && a.hi < b.hi); };
  for (bool changed = true; changed;) {
    changed = false;
    std::sort(bs.begin(), bs.end(), by_lo);
    for (std::size_t i = 0; i + 1 < bs.size() && !changed; ++i) {
      Breakpoint& a = bs[i];
      Breakpoint& b = bs[i + 1];
      if (b.lo > a.hi) continue;
      changed = true;
      if (a.poly.is_zero() || b.poly.is_zero()) {
        a.lo = std::min(a.lo, b.lo);
        a.hi = std::max(a.hi, b.hi);
        a.poly = Polynomial();
        bs.erase(bs.begin() + static_cast<long>(i) + 1);
        break;
      }
      const Polynomial g = gcd(a.poly, b.poly);
      Breakpoint common{std::max(a.lo, b.lo), std::min(a.hi, b.hi), g};
      const bool same = common.lo == common.hi ? g.sign_at(common.lo) == 0
                                               : common.lo < common.hi && holds_root(common, g);
      if (same && holds_root(a, g) && holds_root(b, g)) {
        a = common;
        bs.erase(bs.begin() + static_cast<long>(i) + 1);
      } else {
        refine(a);
        refine(b);
      }
    }
  }
  return bs;
}

// The breakpoints of the D-curve, given its double points `si`.
std::vector<Breakpoint> curve_breakpoints(const DDecomposition& dd, const SelfIntersections& si, const Q& width) {
  const auto [gx, gy] = curve_velocity(dd);
  const Polynomial w = gx * gy.derivative() - gy * gx.derivative();
  std::vector<Polynomial> polys{dd.d, gx, gy, w};
  for (const auto& line : {dd.zero_root, dd.infinite_root, dd.degree_drop})
    if (line) polys.push_back(line->a * dd.n1 + line->b * dd.n2 + line->c * dd.d);
  for (const SingularLines& f : dd.singular) polys.push_back(family_crossings(dd, f));

  std::vector<Breakpoint> bs;
  for (const Polynomial& p : polys) {
    if (p.degree() <= 0) continue;
    const Polynomial sf = square_free_part(p);
    for (const auto& [lo, hi] : isolate_positive_roots(sf, width)) bs.push_back({lo, hi, sf});
  }
  for (const SelfIntersection& p : si.points) {
    bs.push_back({p.t1_lo, p.t1_hi, Polynomial()});
    bs.push_back({p.t2_lo, p.t2_hi, Polynomial()});
  }
  bs = disjoint(std::move(bs));
  // x = 0 first: the curve's end (the zero-root line, in coefficient planes).
  while (!bs.empty() && sgn(bs.front().lo) <= 0) {
    if (bs.front().poly.is_zero() || bs.front().lo == bs.front().hi) {
      bs.erase(bs.begin());  // at or below 0: not on the curve's range
      continue;
    }
    refine(bs.front());
    if (sgn(bs.front().hi) <= 0) bs.erase(bs.begin());
  }
  bs.insert(bs.begin(), Breakpoint{Q(0), Q(0), Polynomial({Q(0), Q(1)})});
  return bs;
}

Q midpoint(const Q& a, const Q& b) { return (a + b) / 2; }

// The open arcs between consecutive breakpoints, each with a rational point inside and the
// sign of its curvature.
std::vector<CurvePiece> cut_pieces(const std::vector<Breakpoint>& breaks, const Polynomial& w) {
  std::vector<CurvePiece> pieces;
  for (std::size_t k = 0; k < breaks.size(); ++k) {
    CurvePiece p;
    p.lo_break = static_cast<int>(k);
    p.lo = breaks[k].hi;
    if (k + 1 < breaks.size()) {
      p.hi_break = static_cast<int>(k + 1);
      p.hi = breaks[k + 1].lo;
      p.mid = midpoint(p.lo, *p.hi);
    } else {
      p.mid = 2 * p.lo + 1;
    }
    p.curvature = w.is_zero() ? 0 : w.sign_at(p.mid);
    pieces.push_back(p);
  }
  return pieces;
}

// ---- The boundary walks ----

BoundaryItem infinity_item() {
  BoundaryItem item;
  item.kind = BoundaryItem::Kind::infinity;
  return item;
}

P2 canonical(const P2& f) { return CGAL::Polynomial_traits_d<P2>::Canonicalize()(f); }

// One of the two halfedges of an edge, the same for both: the edge's key.
const Arrangement::Halfedge* edge_key(Halfedge h) { return std::min(&*h, &*h->twin()); }

// Walks the arrangement's stable faces: which faces each D-curve piece borders, and the
// boundary loops of each component.
class BoundaryWalker {
 public:
  BoundaryWalker(const Arrangement& arr, const std::vector<Real>& critical, const DDecomposition& dd,
                 const std::vector<P2>& polys)
      : arr_(arr), critical_(critical), dd_(dd), velocity_(curve_velocity(dd)) {
    if (dd.has_curve()) curve_poly_ = canonical(polys.front());
    for (const auto& line : {dd.zero_root, dd.infinite_root, dd.degree_drop})
      if (line) lines_.push_back({canonical(line_polynomial(*line)), *line});
  }

  // Sets each piece's left and right component from one located point of it, moving the
  // point off vertices (finitely many). The reason when a point keeps hitting vertices.
  std::optional<std::string> locate(std::vector<CurvePiece>& pieces) {
    std::vector<int> pending(pieces.size());
    for (std::size_t i = 0; i < pending.size(); ++i) pending[i] = static_cast<int>(i);
    for (int attempt = 0; !pending.empty(); ++attempt) {
      if (attempt == 16) return "a point of a D-curve piece kept falling on arrangement vertices";
      std::vector<std::pair<PointQ, int>> pts;
      for (int i : pending) pts.push_back({*dd_.curve_point(pieces[static_cast<std::size_t>(i)].mid), i});
      std::sort(pts.begin(), pts.end());
      std::vector<PointQ> sorted;
      for (const auto& q : pts) sorted.push_back(q.first);
      const std::vector<Location> located = locate_by_slabs(arr_, critical_, sorted);
      std::vector<int> again;
      for (std::size_t k = 0; k < located.size(); ++k) {
        CurvePiece& p = pieces[static_cast<std::size_t>(pts[k].second)];
        const auto* he = boost::get<Halfedge>(&located[k]);
        if (!he) {
          if (face_at(located[k])) throw InternalError("ExactRegion: a D-curve point is inside a face");
          again.push_back(pts[k].second);  // on a vertex: try another point of the piece
          p.mid = p.hi ? midpoint(p.mid, *p.hi) : 2 * p.mid + 1;
          continue;
        }
        const bool agree = lexicographic(p.mid) == ((*he)->direction() == CGAL::ARR_LEFT_TO_RIGHT);
        p.left = (agree ? (*he)->face() : (*he)->twin()->face())->data().component;
        p.right = (agree ? (*he)->twin()->face() : (*he)->face())->data().component;
        pieces_on_edge_[edge_key(*he)].push_back(pts[k].second);
      }
      pending = std::move(again);
    }
    return std::nullopt;
  }

  // The boundary of stable face f, component c: its outer loop first, then its holes.
  ComponentBoundary walk_face(Face f, int c, const std::vector<CurvePiece>& pieces) const {
    ComponentBoundary cb;
    cb.isolated_points = static_cast<int>(f->number_of_isolated_vertices());
    if (f->has_outer_ccb()) cb.loops.push_back(walk(f->outer_ccb(), f, c, pieces, cb));
    else cb.loops.emplace_back();
    for (auto h = f->inner_ccbs_begin(); h != f->inner_ccbs_end(); ++h) cb.loops.push_back(walk(*h, f, c, pieces, cb));
    return cb;
  }

 private:
  // Whether the curve runs in CGAL's ARR_LEFT_TO_RIGHT direction at x: the lexicographic
  // order, so upward along a vertical piece (a constant k1, gx = 0).
  bool lexicographic(const Q& x) const {
    const int sx = velocity_.first.sign_at(x);
    return sx > 0 || (sx == 0 && velocity_.second.sign_at(x) > 0);
  }

  static void push_infinity(std::vector<BoundaryItem>& loop) {
    if (loop.empty() || loop.back().kind != BoundaryItem::Kind::infinity) loop.push_back(infinity_item());
  }

  // One loop, walked with the component on the left.
  std::vector<BoundaryItem> walk(Arrangement::Ccb_halfedge_const_circulator first, Face f, int c,
                                 const std::vector<CurvePiece>& pieces, ComponentBoundary& cb) const {
    std::vector<BoundaryItem> loop;
    auto he = first;
    do {
      const Halfedge h = he;
      if (h->is_fictitious()) {
        push_infinity(loop);
        continue;
      }
      if (h->twin()->face() == f) cb.slit = true;
      const auto mapped = pieces_on_edge_.find(edge_key(h));
      if (mapped != pieces_on_edge_.end()) {
        add_pieces(loop, mapped->second, h, c, pieces);
        continue;
      }
      const P2 support = canonical(h->curve().curve().polynomial_2());
      if (curve_poly_ && support == *curve_poly_) continue;  // the rest of a piece located elsewhere
      add_segment(loop, h, support);
    } while (++he != first);
    return merge_runs(std::move(loop));
  }

  // The pieces located on the edge of h, in the order h walks them.
  void add_pieces(std::vector<BoundaryItem>& loop, std::vector<int> ps, Halfedge h, int c,
                  const std::vector<CurvePiece>& pieces) const {
    const bool l2r = h->direction() == CGAL::ARR_LEFT_TO_RIGHT;
    for (int i : ps) {
      const CurvePiece& p = pieces[static_cast<std::size_t>(i)];
      if ((lexicographic(p.mid) == l2r ? p.left : p.right) != c)
        throw InternalError("ExactRegion: a boundary piece has its component on the wrong side");
    }
    const bool forward = lexicographic(pieces[static_cast<std::size_t>(ps.front())].mid) == l2r;
    std::sort(ps.begin(), ps.end());
    if (!forward) std::reverse(ps.begin(), ps.end());
    for (int i : ps) {
      BoundaryItem item;
      item.kind = BoundaryItem::Kind::piece;
      item.piece = i;
      item.forward = forward;
      loop.push_back(item);
    }
  }

  // A segment of a boundary line (or of another curve) from h's source to its target.
  void add_segment(std::vector<BoundaryItem>& loop, Halfedge h, const P2& support) const {
    const bool source_finite = !h->source()->is_at_open_boundary();
    const bool target_finite = !h->target()->is_at_open_boundary();
    if (!source_finite && !target_finite) {
      push_infinity(loop);
      return;
    }
    BoundaryItem item;
    item.kind = BoundaryItem::Kind::other;
    for (const auto& [poly, line] : lines_)
      if (support == poly) {
        item.kind = BoundaryItem::Kind::line;
        item.line = line;
      }
    auto on_line = [&](const PointQ& q) -> PointQ {
      if (!item.line) return q;
      const Line& L = *item.line;
      if (abs(L.b) >= abs(L.a)) return {q.first, Q(-(L.a * q.first + L.c) / L.b)};
      return {Q(-(L.b * q.second + L.c) / L.a), q.second};
    };
    auto approx = [](Arrangement::Vertex_const_handle v) {
      const auto xy = stable_doubles(v->point());
      return PointQ{Q(xy.first), Q(xy.second)};
    };
    // Direction along h: +k1 when left to right (upward for vertical segments).
    PointQ dir{Q(1), Q(0)};
    if (item.line) {
      const Line& L = *item.line;
      dir = sgn(L.b) == 0 ? PointQ{Q(0), Q(1)} : PointQ{Q(1), Q(-L.a / L.b)};
    }
    if (h->direction() != CGAL::ARR_LEFT_TO_RIGHT) dir = {-dir.first, -dir.second};
    const Q far = Q(1 << 20);
    if (source_finite) item.from = on_line(approx(h->source()));
    if (target_finite) item.to = on_line(approx(h->target()));
    if (!source_finite) item.from = {item.to.first - far * dir.first, item.to.second - far * dir.second};
    if (!target_finite) item.to = {item.from.first + far * dir.first, item.from.second + far * dir.second};
    if (!source_finite) push_infinity(loop);
    loop.push_back(item);
    if (!target_finite) loop.push_back(infinity_item());
  }

  // Lines split by vertices where other curves touch from outside: one item per run, also
  // across the loop's start; one infinity between finite items.
  static std::vector<BoundaryItem> merge_runs(std::vector<BoundaryItem> loop) {
    std::vector<BoundaryItem> merged;
    for (const BoundaryItem& it : loop) {
      if (!merged.empty() && it.kind == BoundaryItem::Kind::line && merged.back().kind == BoundaryItem::Kind::line &&
          merged.back().line == it.line) {
        merged.back().to = it.to;
        continue;
      }
      if (!merged.empty() && it.kind == BoundaryItem::Kind::infinity && merged.back().kind == it.kind) continue;
      merged.push_back(it);
    }
    if (merged.size() > 1 && merged.front().kind == BoundaryItem::Kind::line &&
        merged.back().kind == BoundaryItem::Kind::line && merged.front().line == merged.back().line) {
      merged.front().from = merged.back().from;
      merged.pop_back();
    }
    if (merged.size() > 1 && merged.front().kind == BoundaryItem::Kind::infinity &&
        merged.back().kind == BoundaryItem::Kind::infinity)
      merged.pop_back();
    return merged;
  }

  const Arrangement& arr_;
  const std::vector<Real>& critical_;
  const DDecomposition& dd_;
  const std::pair<Polynomial, Polynomial> velocity_;
  std::optional<P2> curve_poly_;
  std::vector<std::pair<P2, Line>> lines_;
  std::map<const Arrangement::Halfedge*, std::vector<int>> pieces_on_edge_;  // by edge_key
};

}  // namespace

BoundaryStructure ExactRegion::boundary() const {
  BoundaryStructure out;
  const Impl& im = *impl_;
  const DDecomposition& dd = im.dd;
  if (im.topology.never_stable) return out;
  out.components.resize(im.component_faces.size());
  BoundaryWalker walker(im.arr, im.critical, dd, im.polys);
  if (dd.has_curve()) {
    out.self_intersections = find_self_intersections(as_parametric(dd));
    if (out.self_intersections->overlap) {
      out.unsupported = "the D-curve retraces itself";
      return out;
    }
    out.breaks = curve_breakpoints(dd, *out.self_intersections, Q(fraction(1, 1 << 18) * fraction(1, 1 << 18)));
    const auto [gx, gy] = curve_velocity(dd);
    out.pieces = cut_pieces(out.breaks, gx * gy.derivative() - gy * gx.derivative());
    out.unsupported = walker.locate(out.pieces);
    if (out.unsupported) {
      out.pieces.clear();
      out.breaks.clear();
      return out;
    }
  }
  for (std::size_t c = 0; c < im.component_faces.size(); ++c)
    out.components[c] = walker.walk_face(im.component_faces[c], static_cast<int>(c), out.pieces);
  return out;
}

}  // namespace stabgeom::geom
