// ExactRegion's arrangement: the implicit boundary curves, their exact arrangement, its
// faces classified by one exact sample each, and the queries answered from it (membership,
// the exact box). The boundary walks are in region_boundary.cpp; both include CGAL's
// algebraic arrangement headers (geom/detail/arrangement.hpp), which cost about a minute
// to compile, and nothing else does.
#include "geom/detail/cgal_refine.hpp"  // before any CGAL header: it specialises one of their templates

#include <CGAL/Arr_batched_point_location.h>
#include <mpfr.h>

#include <algorithm>
#include <stdexcept>
#include <tuple>
#include <type_traits>

#include "geom/detail/arrangement.hpp"
#include "geom/error.hpp"
#include "geom/region.hpp"
#include "geom/stop.hpp"

namespace stabgeom::geom {
namespace {

using namespace detail;
using P3 = CGAL::Polynomial<P2>;  // in x (outer) over Z[k1, k2]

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

// The critical abscissae of an arrangement of `polys`: the x of every finite vertex, and the
// roots of each curve's leading coefficient in y (its vertical asymptotes and vertical
// components), sorted and distinct.
std::vector<Real> critical_abscissae(const Arrangement& arr, const std::vector<P2>& polys) {
  const AK1 ak;
  std::vector<Real> critical;
  for (auto v = arr.vertices_begin(); v != arr.vertices_end(); ++v)
    if (!v->is_at_open_boundary()) critical.push_back(v->point().x());
  for (const P2& f : polys)
    for (const Real& r : real_roots(ak, f[f.degree()])) critical.push_back(r);
  sort_unique(critical);
  return critical;
}

// The faces below and above a non-vertical edge: a halfedge's face lies on its left, so
// they are the faces of its halfedges directed right to left and left to right.
Face face_below(Halfedge h) { return (h->direction() == CGAL::ARR_RIGHT_TO_LEFT ? h : h->twin())->face(); }
Face face_above(Halfedge h) { return (h->direction() == CGAL::ARR_LEFT_TO_RIGHT ? h : h->twin())->face(); }

// Faces of rational points, found by vertical slabs instead of CGAL's point location.
// Between two consecutive critical abscissae no edge starts, ends or meets another, every
// edge spans the whole slab, and an edge is the arc number k (from below) of its supporting
// curve f there: over a rational x = a in the slab its height is the k-th real root of
// f(a, y). So a point (a, b) lies in the face below the lowest edge above it, or above the
// highest edge below it, and on a curve when b is one of those roots. The batched sweep
// instead builds a curve for every point (the horizontal line through it) and analyses it
// against every curve, about 0.2 ms a point even among conics; here a vertical line costs
// one root isolation per curve. Points on a critical vertical, slabs that no edge crosses,
// and a vertical line whose roots do not match the edges' arc numbers (which would be a
// bug) are left to the sweep: the same faces either way (tests compare the two).
class SlabLocator {
 public:
  SlabLocator(const Arrangement& arr, const std::vector<Real>& critical) : arr_(arr), critical_(critical) {}

  // The location of each point of `sorted` (xy-lexicographic order): a face, or, on a
  // curve, an edge (a point of a slab's interior is no vertex) or a vertex.
  std::vector<Location> locate(const std::vector<PointQ>& sorted) const {
    std::vector<Location> out(sorted.size());
    std::vector<std::optional<Slab>> slabs(critical_.size() + 1);  // built on first use
    std::vector<std::size_t> left;  // indices for the sweep
    for (std::size_t i = 0; i < sorted.size();) {
      std::size_t j = i;
      while (j < sorted.size() && sorted[j].first == sorted[i].first) ++j;
      if (!vertical_line(sorted, i, j, slabs, out))
        for (std::size_t k = i; k < j; ++k) left.push_back(k);
      i = j;
    }
    if (!left.empty()) {
      std::vector<PointQ> rest;
      for (std::size_t k : left) rest.push_back(sorted[k]);
      std::vector<Location> located = locate_sorted(arr_, rest);
      for (std::size_t k = 0; k < left.size(); ++k) out[left[k]] = std::move(located[k]);
    }
    return out;
  }

 private:
  // The edges over one slab, and their supporting curves: edge_of[c][k] is the index in
  // `edges` of arc k of curves[c]. Empty `edges` when the slab is left to the sweep: no
  // edge crosses it, or a curve's arc numbers are not 0 .. m-1, once each.
  struct Slab {
    std::vector<Halfedge> edges;
    std::vector<Traits::Curve_2> curves;
    std::vector<std::vector<int>> edge_of;
  };

  // The slab that holds the rational abscissa a (critical_ holds none of its points).
  Slab slab_at(const Real& a) const {
    Slab slab;
    std::vector<std::pair<std::size_t, int>> arcs;  // (curve, arc number) of each edge
    for (auto e = arr_.edges_begin(); e != arr_.edges_end(); ++e) {
      const auto& arc = e->curve();
      if (arc.is_vertical()) continue;
      if (arc.location(CGAL::ARR_MIN_END) != CGAL::ARR_LEFT_BOUNDARY && !(arc.curve_end_x(CGAL::ARR_MIN_END) < a))
        continue;
      if (arc.location(CGAL::ARR_MAX_END) != CGAL::ARR_RIGHT_BOUNDARY && !(a < arc.curve_end_x(CGAL::ARR_MAX_END)))
        continue;
      std::size_t c = 0;
      while (c < slab.curves.size() && slab.curves[c].id() != arc.curve().id()) ++c;
      if (c == slab.curves.size()) slab.curves.push_back(arc.curve());
      slab.edges.push_back(e);
      arcs.push_back({c, arc.arcno()});
    }
    slab.edge_of.resize(slab.curves.size());
    for (const auto& [c, k] : arcs)
      if (k >= 0) slab.edge_of[c].resize(std::max(slab.edge_of[c].size(), static_cast<std::size_t>(k) + 1), -1);
    for (std::size_t e = 0; e < arcs.size(); ++e) {
      const auto& [c, k] = arcs[e];
      if (k < 0 || slab.edge_of[c][static_cast<std::size_t>(k)] != -1) return {};
      slab.edge_of[c][static_cast<std::size_t>(k)] = static_cast<int>(e);
    }
    for (const auto& v : slab.edge_of)
      if (std::find(v.begin(), v.end(), -1) != v.end()) return {};
    return slab;
  }

  // Points [i, j) of `sorted`, all with x = a: false when they are left to the sweep.
  bool vertical_line(const std::vector<PointQ>& sorted, std::size_t i, std::size_t j,
                     std::vector<std::optional<Slab>>& slabs, std::vector<Location>& out) const {
    const Bound a = to_bound(sorted[i].first);
    const Real ra(a);
    const auto next = std::lower_bound(critical_.begin(), critical_.end(), ra);
    if (next != critical_.end() && *next == ra) return false;  // on a critical vertical
    std::optional<Slab>& cached = slabs[static_cast<std::size_t>(next - critical_.begin())];
    if (!cached) cached = slab_at(ra);
    const Slab& slab = *cached;
    if (slab.edges.empty()) return false;

    // Each curve's heights over x = a: as many as it has arcs over the slab.
    const AK1 ak;
    std::vector<std::vector<Real>> heights;
    for (std::size_t c = 0; c < slab.curves.size(); ++c) {
      heights.push_back(real_roots(ak, restrict_to_vertical(slab.curves[c].polynomial_2(), a)));
      std::sort(heights.back().begin(), heights.back().end());
      if (heights.back().size() != slab.edge_of[c].size()) return false;
    }

    for (std::size_t p = i; p < j; ++p) {
      const Real b(to_bound(sorted[p].second));
      // The lowest height above b and the highest below it, over all curves.
      const Real* above = nullptr;
      const Real* below = nullptr;
      int above_edge = -1, below_edge = -1;
      int on_edge = -1;
      for (std::size_t c = 0; c < slab.curves.size() && on_edge < 0; ++c) {
        const auto& h = heights[c];
        const auto up = std::upper_bound(h.begin(), h.end(), b);
        const auto k = static_cast<std::size_t>(up - h.begin());
        if (up != h.begin() && *(up - 1) == b) on_edge = slab.edge_of[c][k - 1];
        if (up != h.end() && (!above || *up < *above)) above = &*up, above_edge = slab.edge_of[c][k];
        if (up != h.begin() && (!below || *below < *(up - 1))) below = &*(up - 1), below_edge = slab.edge_of[c][k - 1];
      }
      if (on_edge >= 0) out[p] = slab.edges[static_cast<std::size_t>(on_edge)];
      else if (above_edge >= 0) out[p] = face_below(slab.edges[static_cast<std::size_t>(above_edge)]);
      else out[p] = face_above(slab.edges[static_cast<std::size_t>(below_edge)]);
    }
    return true;
  }

  const Arrangement& arr_;
  const std::vector<Real>& critical_;
};

struct Classified {
  std::vector<Face> component_faces;  // the stable faces, in witness order
  std::vector<PointQ> witnesses;      // one per stable face, in the section's coordinates
  std::vector<bool> unbounded;
  int samples = 0;
};

// Samples every face of `arr` (built from `polys`), classifies it and stores the result in
// the face.
Classified classify(Arrangement& arr, const std::vector<P2>& polys, const std::vector<Real>& critical,
                    const Section& section) {
  // Sample points in xy-lexicographic order.
  const AK1 ak;
  std::vector<PointQ> samples;
  for (const Bound& r : separating_rationals(ak, critical)) {
    std::vector<Real> crossings;
    for (const P2& f : polys)
      for (const Real& y : real_roots(ak, restrict_to_vertical(f, r))) crossings.push_back(y);
    sort_unique(crossings);
    for (const Bound& y : separating_rationals(ak, crossings)) samples.push_back({from_bound(r), from_bound(y)});
  }
  const std::vector<Location> located = locate_by_slabs(arr, critical, samples);

  // Faces in the order of their first sample: deterministic.
  Classified c;
  c.samples = static_cast<int>(samples.size());
  std::size_t classified = 0;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    poll_stop();
    const std::optional<Face> face = face_at(located[i]);
    if (!face) throw InternalError("ExactRegion: a sample fell on a curve");
    const PointQ& k = samples[i];
    const bool stable = section.is_stable_at(k.first, k.second);
    FaceData& data = arr.non_const_handle(*face)->data();
    if (data.classified) {
      if (data.stable != stable) throw InternalError("ExactRegion: one face holds stable and unstable samples");
      continue;
    }
    data.classified = true;
    data.stable = stable;
    ++classified;
    if (stable) {
      data.component = static_cast<int>(c.witnesses.size());
      c.witnesses.push_back(k);
      c.component_faces.push_back(*face);
      c.unbounded.push_back((*face)->is_unbounded());
    }
  }
  if (classified != arr.number_of_faces()) throw InternalError("ExactRegion: a face got no sample");
  return c;
}

// 2^k as an exact rational.
Q pow2(long k) { return k >= 0 ? Q(Z(1) << k) : Q(Z(1), Z(1) << -k); }

// floor(log2 |q|) for q != 0.
long binary_exponent(const Q& q) {
  const Q m = abs(q);
  long e = static_cast<long>(mpz_sizeinbase(m.get_num_mpz_t(), 2)) -
           static_cast<long>(mpz_sizeinbase(m.get_den_mpz_t(), 2));
  if (m < pow2(e)) --e;  // now 2^e <= |q| < 2^(e+1)
  return e;
}

// The enclosure of an algebraic number by the cell of the dyadic grid of spacing
// 2^(E - bits), where 2^E <= |v| < 2^(E+1): within 2^-bits relative, and a function of v
// alone. CGAL's own approximations start from the number's current isolating interval,
// whose refinement depends on earlier queries (two calls on one vertex gave different
// ends), so they would make the printed box depend on what was asked before it.
std::pair<Q, Q> dyadic_enclosure(const Real& v, int bits) {
  const AK1 ak;
  if (v == Real(0)) return {Q(0), Q(0)};
  // The binade of v, exactly: from a rough enclosure, compared with 2^E where it is
  // ambiguous.
  const auto [rlo, rhi] = ak.approximate_relative_1_object()(v, 8);
  const bool negative = v < Real(0);
  long e = std::max(binary_exponent(from_bound(rlo)), binary_exponent(from_bound(rhi)));
  const Real edge(to_bound(negative ? Q(-pow2(e)) : pow2(e)));
  if (negative ? edge < v : v < edge) --e;
  const Q w = pow2(e - bits);
  // An enclosure narrower than half a cell holds at most one grid point.
  const auto [alo, ahi] = ak.approximate_relative_1_object()(v, bits + 2);
  const Q lo = from_bound(alo), hi = from_bound(ahi);
  Z i;  // the least grid index at or above lo
  const Q t = lo / w;
  mpz_cdiv_q(i.get_mpz_t(), t.get_num_mpz_t(), t.get_den_mpz_t());
  const Q g = Q(i) * w;
  if (g > hi) return {g - w, g};  // no grid point in [lo, hi]: v is inside one cell
  const Real grid(to_bound(g));
  if (v < grid) return {g - w, g};
  if (grid < v) return {g, g + w};
  return {g, g};
}

// The nearest double to `b`.
double nearest_double(const Bound& b) {
  mpfr_t t;
  mpfr_init2(t, 53);
  mpfr_set_q(t, b.mpq(), MPFR_RNDN);
  const double d = mpfr_get_d(t, MPFR_RNDN);
  mpfr_clear(t);
  return d;
}

// An algebraic number as the nearest double, the same in every run: refined until both
// ends of the enclosure round to the same double, which is then the exact value's, whatever
// the refinement history. Only a value exactly halfway between two doubles never settles;
// after many refinements its lower end is taken.
double stable_double(const Real& v) {
  const AK1 ak;
  for (int bits = 64;; bits *= 2) {
    const auto [lo, hi] = ak.approximate_relative_1_object()(v, bits);
    const double d = nearest_double(lo);
    if (d == nearest_double(hi) || bits >= 4096) return d;
  }
}

ExtremeValue extreme_of(const Arrangement::Vertex& v, bool swapped) {
  const auto xy = stable_doubles(v.point());
  ExtremeValue e;
  std::tie(e.lo, e.hi) = dyadic_enclosure(v.point().x(), 40);
  e.value = xy.first;
  e.at_k1 = swapped ? xy.second : xy.first;
  e.at_k2 = swapped ? xy.first : xy.second;
  return e;
}

// The vertices of least and greatest x on the boundaries of the stable faces (all bounded).
std::pair<ExtremeValue, ExtremeValue> x_extremes(const Arrangement& arr, bool swapped) {
  const Arrangement::Vertex* lo = nullptr;
  const Arrangement::Vertex* hi = nullptr;
  for (auto f = arr.faces_begin(); f != arr.faces_end(); ++f) {
    poll_stop();
    if (!f->data().stable || f->is_unbounded()) continue;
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

// The extremes of k2 over a bounded, non-empty stable set, from horizontal strips: a
// cylindrical decomposition with k2 first. Its critical values are the k2 of the curves'
// horizontal tangents and singular points, of their crossings, of their horizontal
// asymptotes and of their horizontal components (the roots of discriminants, resultants,
// leading coefficients and contents, all taken in k1). Between two consecutive critical
// values the curves cross a horizontal line in the same number of points, which move
// without meeting, so each chord between consecutive crossings stays in one face and the
// line k2 = r meets the stable set for every r of a strip or for none. One rational line
// per strip, its chords tested by the exact stability test, therefore decides which
// strips meet the set, and the supremum (infimum) of k2 is the upper (lower) end of the
// highest (lowest) such strip. Each strip costs univariate root isolation only; CGAL's
// arrangement of the swapped curves, which the box needed before, analysed every curve
// and every pair of curves in two variables again.
class HorizontalStrips {
 public:
  HorizontalStrips(const std::vector<P2>& polys, const Section& section) : section_(section) {
    for (const P2& f : polys) rows_.push_back(transposed(f));  // outer k1, inner k2
  }

  // The box's k2 extremes, or nothing when two curves share a component (a resultant
  // vanishes); the caller then takes the swapped arrangement.
  std::optional<std::pair<ExtremeValue, ExtremeValue>> extremes(const std::vector<PointQ>& witnesses) {
    std::vector<Real> critical;
    if (!critical_values(critical)) return std::nullopt;
    const std::vector<Bound> samples = separating_rationals(ak_, critical);  // one per strip
    auto meets = [&](std::size_t s) { return chord_point(samples[s]).has_value(); };
    std::size_t top = samples.size();
    for (std::size_t s = samples.size(); s-- > 0;)
      if (meets(s)) {
        top = s;
        break;
      }
    if (top == samples.size()) throw InternalError("ExactRegion: no horizontal strip meets a non-empty region");
    std::size_t bottom = top;
    for (std::size_t s = 0; s < top; ++s)
      if (meets(s)) {
        bottom = s;
        break;
      }
    if (bottom == 0 || top + 1 == samples.size())
      throw InternalError("ExactRegion: the horizontal strips of a bounded region reach infinity");
    const Real& sup = critical[top];         // strip s is (critical[s - 1], critical[s])
    const Real& inf = critical[bottom - 1];
    for (const PointQ& w : witnesses) {
      const Real k2(to_bound(w.second));
      if (!(inf < k2 && k2 < sup)) throw InternalError("ExactRegion: a witness lies outside the strips' extremes");
    }
    return std::pair{extreme(inf, samples[bottom], false), extreme(sup, samples[top], true)};
  }

 private:
  void add_roots(const P1& p, std::vector<Real>& out) const {
    for (const Real& r : real_roots(ak_, p)) out.push_back(r);
  }

  bool critical_values(std::vector<Real>& out) const {
    using PT = CGAL::Polynomial_traits_d<P2>;
    std::vector<P2> primitive;
    for (const P2& t : rows_) {
      const P1 content = PT::Univariate_content()(t);  // the horizontal components
      add_roots(content, out);
      const P2 p = CGAL::integral_division(t, P2(content));
      if (p.degree() <= 0) continue;
      add_roots(p.lcoeff(), out);
      const P1 disc = CGAL::resultant(p, CGAL::differentiate(p));
      if (disc.is_zero()) return false;
      add_roots(disc, out);
      for (const P2& q : primitive) {
        const P1 r = CGAL::resultant(p, q);
        if (r.is_zero()) return false;
        add_roots(r, out);
      }
      primitive.push_back(p);
    }
    sort_unique(out);
    return true;
  }

  // A point of the first stable chord of the line k2 = r, when it has one: the simplest
  // rational (least denominator) between its ends, each enclosed to 2^-80 relative, so
  // that a chord next to an exact corner such as k1 = 0 gives that corner.
  std::optional<double> chord_point(const Bound& r) const {
    std::vector<Real> crossings;
    for (const P2& t : rows_) add_roots(restrict_to_vertical(t, r), crossings);
    sort_unique(crossings);
    const std::vector<Bound> xs = separating_rationals(ak_, crossings);
    const Q k2 = from_bound(r);
    for (std::size_t i = 0; i < xs.size(); ++i) {
      if (!section_.is_stable_at(from_bound(xs[i]), k2)) continue;
      if (i == 0 || i + 1 == xs.size())
        throw InternalError("ExactRegion: a bounded region's chord reaches infinity");
      const Bound lo = ak_.approximate_relative_1_object()(crossings[i - 1], 80).first;
      const Bound hi = ak_.approximate_relative_1_object()(crossings[i], 80).second;
      return nearest_double(to_bound(simplest_between(from_bound(lo), from_bound(hi))));
    }
    return std::nullopt;
  }

  // The extreme `v`, the end of the strip sampled at `inside`; the boundary point where it
  // is attained is taken from a chord within 2^-200 (relative) of it.
  ExtremeValue extreme(const Real& v, const Bound& inside, bool upper) const {
    ExtremeValue e;
    std::tie(e.lo, e.hi) = dyadic_enclosure(v, 40);
    e.value = e.at_k2 = stable_double(v);
    // A line between the strip's sample and the extreme, within 2^-200 (relative) of it.
    const auto [near_lo, near_hi] = ak_.approximate_relative_1_object()(v, 200);
    Bound r = inside;
    if (near_lo == near_hi) {  // v is that rational
      const Bound step = CGAL::abs(near_lo - inside);
      const Bound eps = CGAL::max(CGAL::abs(near_lo), Bound(1)) / Bound(to_cgal(Z(1) << 200));
      r = upper ? near_lo - CGAL::min(step, eps) / 2 : near_lo + CGAL::min(step, eps) / 2;
    } else if (upper ? inside < near_lo && Real(near_lo) < v : near_hi < inside && v < Real(near_hi)) {
      r = upper ? near_lo : near_hi;
    }
    const std::optional<double> at = chord_point(r);
    if (!at) throw InternalError("ExactRegion: a strip meets the region at one line and not at another");
    e.at_k1 = *at;
    return e;
  }

  const Section& section_;
  std::vector<P2> rows_;
  AK1 ak_;
};

}  // namespace

namespace detail {

P2 line_polynomial(const Line& line) {
  const Polynomial a({line.c}), b({line.a}), c({line.b});
  return linear_in_k(a, b, c)[0];
}

std::vector<Location> locate_sorted(const Arrangement& arr, const std::vector<PointQ>& pts) {
  Traits traits;
  auto make_point = traits.construct_point_2_object();
  std::vector<Traits::Point_2> points;
  points.reserve(pts.size());
  for (const auto& p : pts) points.push_back(make_point(Real(to_bound(p.first)), Real(to_bound(p.second))));
  std::vector<std::pair<Traits::Point_2, Location>> located;
  CGAL::locate(arr, points.begin(), points.end(), std::back_inserter(located));
  if (located.size() != pts.size()) throw InternalError("ExactRegion: the sweep lost points");
  std::vector<Location> out;
  out.reserve(pts.size());
  for (std::size_t i = 0; i < located.size(); ++i) {
    poll_stop();
    if (located[i].first.x() != Real(to_bound(pts[i].first)))
      throw InternalError("ExactRegion: the sweep reordered the points");
    out.push_back(std::move(located[i].second));
  }
  return out;
}

std::vector<Location> locate_by_slabs(const Arrangement& arr, const std::vector<Real>& critical,
                                      const std::vector<PointQ>& sorted) {
  return SlabLocator(arr, critical).locate(sorted);
}

std::pair<double, double> stable_doubles(const Arrangement::Point_2& p) {
  // As stable_double, for both coordinates.
  const double x = stable_double(p.x());
  const auto& xy = p.xy();
  double y = 0;
  if (!xy.is_y_zero())
    for (int step = 0;; ++step) {
      poll_stop();
      y = nearest_double(xy.lower_bound_y());
      if (y == nearest_double(xy.upper_bound_y()) || step == 256) break;
      xy.refine_y();
    }
  return {x, y};
}

std::optional<Face> face_at(const Location& l) {
  if (const auto* face = boost::get<Face>(&l)) return *face;
  return std::nullopt;
}

}  // namespace detail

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

  impl_->critical = critical_abscissae(arr, polys);
  Classified c = classify(arr, polys, impl_->critical, section);
  t.samples = c.samples;
  t.component_witnesses = c.witnesses;
  t.component_unbounded = c.unbounded;
  impl_->component_faces = std::move(c.component_faces);
  t.components = static_cast<int>(t.component_witnesses.size());
  t.empty = t.components == 0;
  t.unbounded = std::find(t.component_unbounded.begin(), t.component_unbounded.end(), true) !=
                t.component_unbounded.end();
}

std::optional<ExactBox> ExactRegion::exact_box() const {
  const RegionTopology& t = impl_->topology;
  if (t.empty || t.unbounded) return std::nullopt;
  const auto [k1_inf, k1_sup] = x_extremes(impl_->arr, false);
  if (auto k2 = HorizontalStrips(impl_->polys, impl_->section).extremes(t.component_witnesses))
    return ExactBox{k1_inf, k1_sup, k2->first, k2->second};
  return exact_box_by_swapping();
}

std::optional<ExactBox> ExactRegion::exact_box_by_swapping() const {
  const RegionTopology& t = impl_->topology;
  if (t.empty || t.unbounded) return std::nullopt;
  const auto [k1_inf, k1_sup] = x_extremes(impl_->arr, false);
  // The same curves with k1 and k2 swapped: its x-extremes are the k2-extremes.
  const auto make_curve = impl_->traits.construct_curve_2_object();
  std::vector<Traits::Curve_2> swapped_curves;
  for (const P2& f : impl_->polys) swapped_curves.push_back(make_curve(transposed(f)));
  Arrangement swapped_arr(&impl_->traits);
  CGAL::insert(swapped_arr, swapped_curves.begin(), swapped_curves.end());
  // Its faces mirror the topology's, so its stable faces are those of the components'
  // witnesses, swapped: located, not sampled and classified again.
  std::vector<PointQ> mirrored;
  for (const PointQ& w : t.component_witnesses) mirrored.push_back({w.second, w.first});
  std::sort(mirrored.begin(), mirrored.end());
  int stable_faces = 0;
  for (const Location& l : locate_sorted(swapped_arr, mirrored)) {
    const std::optional<Face> face = face_at(l);
    if (!face) throw InternalError("ExactRegion: a component's witness lies on a swapped curve");
    FaceData& data = swapped_arr.non_const_handle(*face)->data();
    if (data.stable) throw InternalError("ExactRegion: two components' witnesses share a swapped face");
    data.classified = data.stable = true;
    ++stable_faces;
  }
  if (stable_faces != t.components)
    throw InternalError("ExactRegion: the swapped arrangement disagrees on the components");
  const auto [k2_inf, k2_sup] = x_extremes(swapped_arr, true);
  return ExactBox{k1_inf, k1_sup, k2_inf, k2_sup};
}

ExactRegion::~ExactRegion() = default;
ExactRegion::ExactRegion(ExactRegion&&) noexcept = default;
ExactRegion& ExactRegion::operator=(ExactRegion&&) noexcept = default;

const Section& ExactRegion::section() const { return impl_->section; }
const DDecomposition& ExactRegion::decomposition() const { return impl_->dd; }
const RegionTopology& ExactRegion::topology() const { return impl_->topology; }

std::vector<bool> ExactRegion::contains(const std::vector<PointQ>& points) const {
  return contains_impl(points, false);
}

std::vector<bool> ExactRegion::contains_by_sweep(const std::vector<PointQ>& points) const {
  return contains_impl(points, true);
}

std::vector<bool> ExactRegion::contains_impl(const std::vector<PointQ>& points, bool sweep) const {
  std::vector<bool> out(points.size(), false);
  if (impl_->topology.never_stable) return out;
  std::vector<std::size_t> order(points.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return points[a] < points[b]; });
  std::vector<PointQ> sorted;
  for (std::size_t i : order) sorted.push_back(points[i]);
  // Equal points would be reported once by the sweep; locate distinct ones.
  sorted.erase(std::unique(sorted.begin(), sorted.end()), sorted.end());
  std::vector<std::optional<Face>> faces;
  for (const Location& l : sweep ? locate_sorted(impl_->arr, sorted) : locate_by_slabs(impl_->arr, impl_->critical, sorted))
    faces.push_back(face_at(l));
  for (std::size_t i = 0, k = 0; i < order.size(); ++i) {
    while (sorted[k] != points[order[i]]) ++k;
    out[order[i]] = faces[k] && (*faces[k])->data().stable;
  }
  return out;
}

RegionTopology region_topology(const Section& section) { return ExactRegion(section).topology(); }

}  // namespace stabgeom::geom
