// The only translation unit that includes CGAL's algebraic arrangement headers (they cost
// about a minute to compile): everything else sees region.hpp.
#include <CGAL/Arr_algebraic_segment_traits_2.h>
#include <CGAL/Arr_batched_point_location.h>
#include <CGAL/Arr_point_location_result.h>
#include <CGAL/Arrangement_2.h>

#include <algorithm>
#include <map>
#include <stdexcept>
#include <type_traits>

#include "geom/detail/cgal_bridge.hpp"
#include "geom/curve.hpp"
#include "geom/error.hpp"
#include "geom/region.hpp"
#include "geom/roots.hpp"

namespace stabgeom::geom {
namespace {

// A boundary step through infinity (an unbounded component).
BoundaryItem infinity_item() {
  BoundaryItem item;
  item.kind = BoundaryItem::Kind::infinity;
  return item;
}


using namespace detail;
using Traits = CGAL::Arr_algebraic_segment_traits_2<Integer>;
using Arrangement = CGAL::Arrangement_2<Traits>;
using P3 = CGAL::Polynomial<P2>;  // in x (outer) over Z[k1, k2]
static_assert(std::is_same_v<Traits::Polynomial_2, P2>);
static_assert(std::is_same_v<Traits::Algebraic_real_1, Real>);

Integer scaled(const Q& c, const Z& l) { return to_cgal(c.get_num() * (l / c.get_den())); }

const P2& k1_var() { return first_var(); }
const P2& k2_var() { return second_var(); }

// a(x) + k1 b(x) + k2 c(x) as a polynomial in x over Z[k1, k2], times a positive integer.
P3 linear_in_k(const Polynomial& a, const Polynomial& b, const Polynomial& c) {
  const Z l = common_denominator({&a, &b, &c});
  const int n = std::max({a.degree(), b.degree(), c.degree(), 0});
  std::vector<P2> coeffs;
  for (int t = 0; t <= n; ++t)
    coeffs.push_back(P2(P1(scaled(a[t], l))) + P2(P1(scaled(b[t], l))) * k1_var() +
                     P2(P1(scaled(c[t], l))) * k2_var());
  return P3(coeffs.begin(), coeffs.end());
}

P3 constant_in_k(const Polynomial& g) {
  const Z l = common_denominator({&g});
  std::vector<P2> coeffs;
  for (int t = 0; t <= g.degree(); ++t) coeffs.push_back(P2(P1(scaled(g[t], l))));
  return P3(coeffs.begin(), coeffs.end());
}

P2 line_polynomial(const Line& line) {
  const Polynomial a({line.c}), b({line.a}), c({line.b});
  return linear_in_k(a, b, c)[0];
}

bool depends_on_k(const P2& f) { return CGAL::total_degree(f) > 0; }

// The implicit equations of all boundary pieces.
std::vector<P2> boundary_polynomials(const DDecomposition& dd) {
  std::vector<P2> out;
  auto add = [&](const P2& f) {
    if (f.is_zero() || !depends_on_k(f)) return;
    const P2 g = square_free(f);
    for (const P2& h : out)
      if (h == g) return;
    out.push_back(g);
  };
  if (dd.has_curve()) {
    const Polynomial zero;
    // d(x) k1 - n1(x) and d(x) k2 - n2(x): k = n/d on the curve.
    const P3 e1 = linear_in_k(Q(-1) * dd.n1, dd.d, zero);
    const P3 e2 = linear_in_k(Q(-1) * dd.n2, zero, dd.d);
    add(CGAL::resultant(e1, e2));
  }
  for (const SingularLines& s : dd.singular)
    add(CGAL::resultant(linear_in_k(s.r0, s.r1, s.r2), constant_in_k(s.at)));
  if (dd.zero_root) add(line_polynomial(*dd.zero_root));
  if (dd.infinite_root) add(line_polynomial(*dd.infinite_root));
  if (dd.degree_drop) add(line_polynomial(*dd.degree_drop));
  return out;
}

// f(r, k2) as a univariate integer polynomial in k2 (times a positive rational).
P1 restrict_to_vertical(const P2& f, const Bound& r) {
  std::vector<Bound> c;
  for (int i = 0; i <= f.degree(); ++i) c.push_back(f[i].evaluate(r));
  Z l = 1;
  for (const Bound& b : c) mpz_lcm(l.get_mpz_t(), l.get_mpz_t(), mpq_denref(b.mpq()));
  std::vector<Integer> z;
  for (const Bound& b : c) {
    Q q = from_bound(b);
    z.push_back(to_cgal(q.get_num() * (l / q.get_den())));
  }
  return P1(z.begin(), z.end());
}

std::vector<Real> real_roots(const AK1& ak, const P1& p) {
  std::vector<Real> roots;
  if (CGAL::degree(p) <= 0) return roots;
  ak.solve_1_object()(p, false, std::back_inserter(roots));
  return roots;
}

void sort_unique(std::vector<Real>& v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
}

// Rationals strictly between consecutive values, and one beyond each end (integers, so
// that the samples stay small).
std::vector<Bound> separating_rationals(const AK1& ak, const std::vector<Real>& sorted) {
  if (sorted.empty()) return {Bound(0)};
  auto integer_bound = [](const Bound& b, bool below) {
    Z z;
    if (below) mpz_fdiv_q(z.get_mpz_t(), mpq_numref(b.mpq()), mpq_denref(b.mpq()));
    else mpz_cdiv_q(z.get_mpz_t(), mpq_numref(b.mpq()), mpq_denref(b.mpq()));
    return Bound(Integer(z.get_mpz_t()));
  };
  std::vector<Bound> out;
  out.push_back(integer_bound(sorted.front().low(), true) - Bound(1));
  for (std::size_t i = 0; i + 1 < sorted.size(); ++i)
    out.push_back(ak.bound_between_1_object()(sorted[i], sorted[i + 1]));
  out.push_back(integer_bound(sorted.back().high(), false) + Bound(1));
  return out;
}

using Result = CGAL::Arr_point_location_result<Arrangement>;

// Locates points given in xy-lexicographic order; the batched sweep reports them in that
// order, which is checked.
std::vector<const void*> locate_sorted(const Arrangement& arr, const std::vector<PointQ>& pts) {
  Traits traits;
  auto make_point = traits.construct_point_2_object();
  std::vector<Traits::Point_2> points;
  points.reserve(pts.size());
  for (const auto& p : pts) points.push_back(make_point(Real(to_bound(p.first)), Real(to_bound(p.second))));
  std::vector<std::pair<Traits::Point_2, Result::Type>> located;
  CGAL::locate(arr, points.begin(), points.end(), std::back_inserter(located));
  if (located.size() != pts.size()) throw InternalError("ExactRegion: the sweep lost points");
  std::vector<const void*> faces;
  faces.reserve(pts.size());
  for (std::size_t i = 0; i < located.size(); ++i) {
    if (located[i].first.x() != Real(to_bound(pts[i].first)))
      throw InternalError("ExactRegion: the sweep reordered the points");
    const auto* face = boost::get<Arrangement::Face_const_handle>(&located[i].second);
    faces.push_back(face ? static_cast<const void*>(&**face) : nullptr);
  }
  return faces;
}

struct Classified {
  std::map<const void*, bool> face_stable;
  std::vector<const void*> component_faces;  // the stable faces, in witness order
  std::vector<PointQ> witnesses;  // one per stable face, in the section's coordinates
  std::vector<bool> unbounded;
  int samples = 0;
};

// Samples every face of `arr` (built from `polys`) and classifies it. With `swapped`, the
// arrangement's x is the section's k2.
Classified classify(const Arrangement& arr, const std::vector<P2>& polys, const Section& section, bool swapped) {
  // Critical abscissae: finite vertices, and roots of each curve's leading coefficient in
  // y (vertical asymptotes and vertical components).
  const AK1 ak;
  std::vector<Real> critical;
  for (auto v = arr.vertices_begin(); v != arr.vertices_end(); ++v)
    if (!v->is_at_open_boundary()) critical.push_back(v->point().x());
  for (const P2& f : polys)
    for (const Real& r : real_roots(ak, f[f.degree()])) critical.push_back(r);
  sort_unique(critical);

  // Sample points in xy-lexicographic order.
  std::vector<PointQ> samples;
  for (const Bound& r : separating_rationals(ak, critical)) {
    std::vector<Real> crossings;
    for (const P2& f : polys)
      for (const Real& y : real_roots(ak, restrict_to_vertical(f, r))) crossings.push_back(y);
    sort_unique(crossings);
    for (const Bound& y : separating_rationals(ak, crossings)) samples.push_back({from_bound(r), from_bound(y)});
  }
  const std::vector<const void*> faces = locate_sorted(arr, samples);

  // Faces in the order of their first sample: deterministic.
  Classified c;
  c.samples = static_cast<int>(samples.size());
  for (std::size_t i = 0; i < samples.size(); ++i) {
    if (!faces[i]) throw InternalError("ExactRegion: a sample fell on a curve");
    const PointQ k = swapped ? PointQ{samples[i].second, samples[i].first} : samples[i];
    const bool stable = section.is_stable_at(k.first, k.second);
    auto [it, inserted] = c.face_stable.emplace(faces[i], stable);
    if (inserted) {
      if (stable) {
        c.witnesses.push_back(k);
        c.component_faces.push_back(faces[i]);
        c.unbounded.push_back(static_cast<const Arrangement::Face*>(faces[i])->is_unbounded());
      }
    } else if (it->second != stable) {
      throw InternalError("ExactRegion: one face holds stable and unstable samples");
    }
  }
  if (c.face_stable.size() != arr.number_of_faces()) throw InternalError("ExactRegion: a face got no sample");
  return c;
}

ExtremeValue extreme_of(const Arrangement::Vertex& v, bool swapped) {
  const AK1 ak;
  const auto [lo, hi] = ak.approximate_relative_1_object()(v.point().x(), 40);
  const auto xy = v.point().to_double();
  ExtremeValue e;
  e.lo = from_bound(lo);
  e.hi = from_bound(hi);
  e.value = to_double((e.lo + e.hi) / 2);
  e.at_k1 = swapped ? xy.second : xy.first;
  e.at_k2 = swapped ? xy.first : xy.second;
  return e;
}

// The vertices of least and greatest x on the boundaries of the stable faces (all bounded).
std::pair<ExtremeValue, ExtremeValue> x_extremes(const Arrangement& arr, const std::map<const void*, bool>& face_stable,
                                                 bool swapped) {
  const Arrangement::Vertex* lo = nullptr;
  const Arrangement::Vertex* hi = nullptr;
  for (auto f = arr.faces_begin(); f != arr.faces_end(); ++f) {
    if (!face_stable.at(&*f) || f->is_unbounded()) continue;
    auto he = f->outer_ccb(), first = he;
    do {
      const Arrangement::Vertex& v = *he->source();
      if (!lo || v.point().x() < lo->point().x()) lo = &v;
      if (!hi || v.point().x() > hi->point().x()) hi = &v;
    } while (++he != first);
  }
  if (!lo) throw InternalError("ExactRegion: no vertex on a bounded stable face");
  return {extreme_of(*lo, swapped), extreme_of(*hi, swapped)};
}

P2 transposed(const P2& f) { return CGAL::Polynomial_traits_d<P2>::Swap()(f, 0, 1); }

}  // namespace

struct ExactRegion::Impl {
  Section section;
  DDecomposition dd;
  std::vector<P2> polys;  // the implicit boundary curves
  RegionTopology topology;
  Traits traits;
  Arrangement arr{&traits};
  std::map<const void*, bool> face_stable;
  std::vector<const void*> component_faces;
};

ExactRegion::ExactRegion(const Section& section) : impl_(std::make_unique<Impl>()) {
  impl_->section = section;
  RegionTopology& t = impl_->topology;
  impl_->dd = decompose(section);
  const DDecomposition& dd = impl_->dd;
  if (dd.never_stable) {
    t.never_stable = dd.never_stable;
    return;
  }
  impl_->polys = boundary_polynomials(dd);
  const std::vector<P2>& polys = impl_->polys;
  t.curves = static_cast<int>(polys.size());

  Arrangement& arr = impl_->arr;
  const auto make_curve = impl_->traits.construct_curve_2_object();
  std::vector<Traits::Curve_2> curves;
  for (const P2& f : polys) curves.push_back(make_curve(f));
  CGAL::insert(arr, curves.begin(), curves.end());
  t.vertices = static_cast<int>(arr.number_of_vertices());
  t.edges = static_cast<int>(arr.number_of_edges());
  t.faces = static_cast<int>(arr.number_of_faces());

  Classified c = classify(arr, polys, section, false);
  t.samples = c.samples;
  t.component_witnesses = c.witnesses;
  t.component_unbounded = c.unbounded;
  impl_->face_stable = std::move(c.face_stable);
  impl_->component_faces = std::move(c.component_faces);
  t.components = static_cast<int>(t.component_witnesses.size());
  t.empty = t.components == 0;
  t.unbounded = std::find(t.component_unbounded.begin(), t.component_unbounded.end(), true) !=
                t.component_unbounded.end();

}

std::optional<ExactBox> ExactRegion::exact_box() const {
  const RegionTopology& t = impl_->topology;
  if (t.empty || t.unbounded) return std::nullopt;
  const auto [k1_inf, k1_sup] = x_extremes(impl_->arr, impl_->face_stable, false);
  // The same curves with k1 and k2 swapped: its x-extremes are the k2-extremes.
  const auto make_curve = impl_->traits.construct_curve_2_object();
  std::vector<P2> swapped_polys;
  std::vector<Traits::Curve_2> swapped_curves;
  for (const P2& f : impl_->polys) {
    swapped_polys.push_back(transposed(f));
    swapped_curves.push_back(make_curve(swapped_polys.back()));
  }
  Arrangement swapped_arr(&impl_->traits);
  CGAL::insert(swapped_arr, swapped_curves.begin(), swapped_curves.end());
  const Classified sc = classify(swapped_arr, swapped_polys, impl_->section, true);
  if (static_cast<int>(sc.witnesses.size()) != t.components)
    throw InternalError("ExactRegion: the swapped arrangement disagrees on the components");
  const auto [k2_inf, k2_sup] = x_extremes(swapped_arr, sc.face_stable, true);
  return ExactBox{k1_inf, k1_sup, k2_inf, k2_sup};
}

ExactRegion::~ExactRegion() = default;
ExactRegion::ExactRegion(ExactRegion&&) noexcept = default;
ExactRegion& ExactRegion::operator=(ExactRegion&&) noexcept = default;

const Section& ExactRegion::section() const { return impl_->section; }
const DDecomposition& ExactRegion::decomposition() const { return impl_->dd; }
const RegionTopology& ExactRegion::topology() const { return impl_->topology; }

std::vector<bool> ExactRegion::contains(const std::vector<PointQ>& points) const {
  std::vector<bool> out(points.size(), false);
  if (impl_->topology.never_stable) return out;
  std::vector<std::size_t> order(points.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return points[a] < points[b]; });
  std::vector<PointQ> sorted;
  for (std::size_t i : order) sorted.push_back(points[i]);
  // Equal points would be reported once; locate distinct ones.
  sorted.erase(std::unique(sorted.begin(), sorted.end()), sorted.end());
  const std::vector<const void*> faces = locate_sorted(impl_->arr, sorted);
  for (std::size_t i = 0, k = 0; i < order.size(); ++i) {
    while (sorted[k] != points[order[i]]) ++k;
    out[order[i]] = faces[k] && impl_->face_stable.at(faces[k]);
  }
  return out;
}

namespace {

// ---- The D-curve's breakpoints and pieces (BoundaryStructure) ----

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
  if (sgn(b.poly.evaluate(m)) == 0) b.lo = b.hi = m;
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
      const bool same = common.lo == common.hi ? sgn(g.evaluate(common.lo)) == 0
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

std::vector<Breakpoint> curve_breakpoints(const DDecomposition& dd, const Q& width, std::optional<std::string>& unsupported) {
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
  const SelfIntersections si = find_self_intersections(as_parametric(dd));
  if (si.overlap) unsupported = "the D-curve retraces itself";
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

}  // namespace

BoundaryStructure ExactRegion::boundary() const {
  BoundaryStructure out;
  const Impl& im = *impl_;
  const DDecomposition& dd = im.dd;
  if (im.topology.never_stable) return out;
  out.components.resize(im.component_faces.size());
  std::map<const void*, int> component_of;
  for (std::size_t c = 0; c < im.component_faces.size(); ++c) component_of[im.component_faces[c]] = static_cast<int>(c);
  auto component = [&](Arrangement::Face_const_handle f) {
    const auto it = component_of.find(&*f);
    return it == component_of.end() ? -1 : it->second;
  };

  const auto canonical = [](const P2& f) { return CGAL::Polynomial_traits_d<P2>::Canonicalize()(f); };
  std::optional<P2> curve_poly;
  if (dd.has_curve()) curve_poly = canonical(im.polys.front());
  std::vector<std::pair<P2, Line>> lines;
  for (const auto& line : {dd.zero_root, dd.infinite_root, dd.degree_drop})
    if (line) lines.push_back({canonical(line_polynomial(*line)), *line});

  // Pieces, and which edge each lies on.
  std::map<const void*, std::vector<int>> pieces_on_edge;
  auto edge_key = [](Arrangement::Halfedge_const_handle h) {
    return std::min(static_cast<const void*>(&*h), static_cast<const void*>(&*h->twin()));
  };
  // Named, not a structured binding: lambdas below capture them (clang 14 cannot capture bindings).
  const auto velocity = curve_velocity(dd);
  const Polynomial &gx = velocity.first, &gy = velocity.second;
  // Whether the curve runs in CGAL's ARR_LEFT_TO_RIGHT direction at x: the lexicographic
  // order, so upward along a vertical piece (a constant k1, gx = 0).
  auto lexicographic = [&](const Q& x) {
    const int sx = sgn(gx.evaluate(x));
    return sx > 0 || (sx == 0 && sgn(gy.evaluate(x)) > 0);
  };
  if (dd.has_curve()) {
    out.breaks = curve_breakpoints(dd, Q(fraction(1, 1 << 18) * fraction(1, 1 << 18)), out.unsupported);
    if (out.unsupported) {
      out.breaks.clear();
      return out;
    }
    const Polynomial w = gx * gy.derivative() - gy * gx.derivative();
    for (std::size_t k = 0; k < out.breaks.size(); ++k) {
      CurvePiece p;
      p.lo_break = static_cast<int>(k);
      p.lo = out.breaks[k].hi;
      if (k + 1 < out.breaks.size()) {
        p.hi_break = static_cast<int>(k + 1);
        p.hi = out.breaks[k + 1].lo;
        p.mid = midpoint(p.lo, *p.hi);
      } else {
        p.mid = 2 * p.lo + 1;
      }
      p.curvature = w.is_zero() ? 0 : sgn(w.evaluate(p.mid));
      out.pieces.push_back(p);
    }
    // Locate one point of each piece (moving it off vertices, which are finitely many).
    std::vector<int> pending(out.pieces.size());
    for (std::size_t i = 0; i < pending.size(); ++i) pending[i] = static_cast<int>(i);
    for (int attempt = 0; !pending.empty(); ++attempt) {
      if (attempt == 16) {
        out.unsupported = "a point of a D-curve piece kept falling on arrangement vertices";
        out.pieces.clear();
        out.breaks.clear();
        return out;
      }
      std::vector<std::pair<PointQ, int>> pts;
      for (int i : pending) pts.push_back({*dd.curve_point(out.pieces[static_cast<std::size_t>(i)].mid), i});
      std::sort(pts.begin(), pts.end());
      std::vector<PointQ> sorted;
      for (const auto& q : pts) sorted.push_back(q.first);
      Traits traits;
      auto make_point = traits.construct_point_2_object();
      std::vector<Traits::Point_2> cgal_points;
      for (const auto& q : sorted) cgal_points.push_back(make_point(Real(to_bound(q.first)), Real(to_bound(q.second))));
      std::vector<std::pair<Traits::Point_2, Result::Type>> located;
      CGAL::locate(im.arr, cgal_points.begin(), cgal_points.end(), std::back_inserter(located));
      if (located.size() != pts.size()) throw InternalError("ExactRegion: the sweep lost points");
      std::vector<int> again;
      for (std::size_t k = 0; k < located.size(); ++k) {
        CurvePiece& p = out.pieces[static_cast<std::size_t>(pts[k].second)];
        const auto* he = boost::get<Arrangement::Halfedge_const_handle>(&located[k].second);
        if (!he) {
          if (boost::get<Arrangement::Face_const_handle>(&located[k].second))
            throw InternalError("ExactRegion: a D-curve point is inside a face");
          again.push_back(pts[k].second);  // on a vertex: try another point of the piece
          p.mid = p.hi ? midpoint(p.mid, *p.hi) : 2 * p.mid + 1;
          continue;
        }
        const bool agree = lexicographic(p.mid) == ((*he)->direction() == CGAL::ARR_LEFT_TO_RIGHT);
        const auto left = agree ? (*he)->face() : (*he)->twin()->face();
        const auto right = agree ? (*he)->twin()->face() : (*he)->face();
        p.left = component(left);
        p.right = component(right);
        pieces_on_edge[edge_key(*he)].push_back(pts[k].second);
      }
      pending = std::move(again);
    }
  }

  // The boundary loops of each component, walked with the component on the left.
  auto rational_near = [](double v) { return Q(v); };
  for (std::size_t c = 0; c < im.component_faces.size(); ++c) {
    const auto* f = static_cast<const Arrangement::Face*>(im.component_faces[c]);
    ComponentBoundary& cb = out.components[c];
    cb.isolated_points = static_cast<int>(f->number_of_isolated_vertices());
    auto walk = [&](Arrangement::Ccb_halfedge_const_circulator first) {
      std::vector<BoundaryItem> loop;
      auto he = first;
      do {
        Arrangement::Halfedge_const_handle h = he;
        if (h->is_fictitious()) {
          if (loop.empty() || loop.back().kind != BoundaryItem::Kind::infinity)
            loop.push_back(infinity_item());
          continue;
        }
        if (&*h->twin()->face() == f) cb.slit = true;
        const bool l2r = h->direction() == CGAL::ARR_LEFT_TO_RIGHT;
        const auto mapped = pieces_on_edge.find(edge_key(h));
        if (mapped != pieces_on_edge.end()) {
          std::vector<int> ps = mapped->second;
          for (int i : ps) {
            const CurvePiece& p = out.pieces[static_cast<std::size_t>(i)];
            const bool forward = lexicographic(p.mid) == l2r;
            if ((forward ? p.left : p.right) != static_cast<int>(c))
              throw InternalError("ExactRegion: a boundary piece has its component on the wrong side");
          }
          const bool forward = lexicographic(out.pieces[static_cast<std::size_t>(ps.front())].mid) == l2r;
          std::sort(ps.begin(), ps.end());
          if (!forward) std::reverse(ps.begin(), ps.end());
          for (int i : ps) {
            BoundaryItem item;
            item.kind = BoundaryItem::Kind::piece;
            item.piece = i;
            item.forward = forward;
            loop.push_back(item);
          }
          continue;
        }
        const P2 support = canonical(h->curve().curve().polynomial_2());
        if (curve_poly && support == *curve_poly) continue;  // the rest of a piece located elsewhere
        const bool source_finite = !h->source()->is_at_open_boundary();
        const bool target_finite = !h->target()->is_at_open_boundary();
        BoundaryItem item;
        item.kind = BoundaryItem::Kind::other;
        for (const auto& [poly, line] : lines)
          if (support == poly) {
            item.kind = BoundaryItem::Kind::line;
            item.line = line;
          }
        // Direction along h: +k1 when left to right (upward for vertical segments).
        auto on_line = [&](const PointQ& q) -> PointQ {
          if (!item.line) return q;
          const Line& L = *item.line;
          if (abs(L.b) >= abs(L.a)) return {q.first, Q(-(L.a * q.first + L.c) / L.b)};
          return {Q(-(L.b * q.second + L.c) / L.a), q.second};
        };
        auto approx = [&](Arrangement::Vertex_const_handle v) {
          const auto xy = v->point().to_double();
          return PointQ{rational_near(xy.first), rational_near(xy.second)};
        };
        if (!source_finite && !target_finite) {
          if (loop.empty() || loop.back().kind != BoundaryItem::Kind::infinity)
            loop.push_back(infinity_item());
          continue;
        }
        PointQ dir{Q(1), Q(0)};
        if (item.line) {
          const Line& L = *item.line;
          dir = sgn(L.b) == 0 ? PointQ{Q(0), Q(1)} : PointQ{Q(1), Q(-L.a / L.b)};
        }
        if (!l2r) dir = {-dir.first, -dir.second};
        const Q far = Q(1 << 20);
        if (source_finite) item.from = on_line(approx(h->source()));
        if (target_finite) item.to = on_line(approx(h->target()));
        if (!source_finite) item.from = {item.to.first - far * dir.first, item.to.second - far * dir.second};
        if (!target_finite) item.to = {item.from.first + far * dir.first, item.from.second + far * dir.second};
        if (!source_finite && (loop.empty() || loop.back().kind != BoundaryItem::Kind::infinity))
          loop.push_back(infinity_item());
        loop.push_back(item);
        if (!target_finite) loop.push_back(infinity_item());
      } while (++he != first);
      // Lines split by vertices where other curves touch from outside: one item per run.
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
      // The loop is cyclic: join a run split across its start.
      if (merged.size() > 1 && merged.front().kind == BoundaryItem::Kind::line &&
          merged.back().kind == BoundaryItem::Kind::line && merged.front().line == merged.back().line) {
        merged.front().from = merged.back().from;
        merged.pop_back();
      }
      if (merged.size() > 1 && merged.front().kind == BoundaryItem::Kind::infinity &&
          merged.back().kind == BoundaryItem::Kind::infinity)
        merged.pop_back();
      return merged;
    };
    if (f->has_outer_ccb()) cb.loops.push_back(walk(f->outer_ccb()));
    else cb.loops.emplace_back();
    for (auto h = f->inner_ccbs_begin(); h != f->inner_ccbs_end(); ++h) cb.loops.push_back(walk(*h));
  }
  return out;
}

RegionTopology region_topology(const Section& section) { return ExactRegion(section).topology(); }

}  // namespace stabgeom::geom
