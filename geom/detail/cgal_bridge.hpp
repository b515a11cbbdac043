// Internal: the bridge between stabgeom's exact types and CGAL's algebraic kernels, for
// the translation units that include those (region_exact.cpp, region_boundary.cpp,
// curve_exact.cpp). Not part
// of the public headers: it drags in CGAL's polynomial and kernel headers.
#pragma once

#include "geom/detail/cgal_refine.hpp"  // first: it specialises a CGAL template

#include <CGAL/Algebraic_kernel_d_1.h>
#include <CGAL/Algebraic_kernel_d/Algebraic_curve_kernel_2.h>
#include <CGAL/Gmpq.h>
#include <CGAL/Gmpz.h>
#include <CGAL/Polynomial.h>
#include <CGAL/Polynomial_traits_d.h>

#include <initializer_list>

#include "geom/polynomial.hpp"

namespace stabgeom::geom::detail {

using Integer = CGAL::Gmpz;
using AK1 = CGAL::Algebraic_kernel_d_1<Integer>;
using AK2 = CGAL::Algebraic_curve_kernel_2<AK1>;
using P1 = CGAL::Polynomial<Integer>;
using P2 = AK2::Polynomial_2;  // inner variable x (first), outer y (second)
using Real = AK1::Algebraic_real_1;
using Bound = AK1::Bound;      // CGAL::Gmpq

inline Integer to_cgal(const Z& z) { return Integer(z.get_mpz_t()); }
inline Bound to_bound(const Q& q) { return Bound(q.get_mpq_t()); }
inline Q from_bound(const Bound& b) { return Q(b.mpq()); }

// The least positive integer clearing every denominator of the given polynomials.
inline Z common_denominator(std::initializer_list<const Polynomial*> ps) {
  Z l = 1;
  for (const Polynomial* p : ps)
    for (const Q& c : p->coefficients()) mpz_lcm(l.get_mpz_t(), l.get_mpz_t(), c.get_den_mpz_t());
  return l;
}

// An integer polynomial as a rational one.
inline Polynomial to_rational(const P1& p) {
  std::vector<Q> c;
  for (int i = 0; i <= p.degree(); ++i) c.push_back(Q(mpz_class(p[i].mpz())));
  return Polynomial(std::move(c));
}

inline P2 square_free(const P2& f) { return CGAL::Polynomial_traits_d<P2>::Make_square_free()(f); }

inline P2 constant(const Z& z) { return P2(P1(to_cgal(z))); }
// The first (inner) and second (outer) variables.
inline const P2& first_var() {
  static const P2 v(P1(Integer(0), Integer(1)));
  return v;
}
inline const P2& second_var() {
  static const P2 v(P1(Integer(0)), P1(Integer(1)));
  return v;
}

}  // namespace stabgeom::geom::detail
