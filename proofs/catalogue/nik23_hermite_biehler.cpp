// nik23.stmt3_6 and nik23.stmt3_7 (nik23.kuznetsov-nikolaev is data): properties of stable
// polynomials and of the derivatives of the Hermite-Biehler polynomials U, V.
#include "proofs/catalogue/common.hpp"

#include <cmath>

#include "geom/roots.hpp"

namespace stabgeom::proofs::builtin::nik23_hermite_biehler {
namespace {

// The distinct real roots of p, as isolating intervals, and whether all roots are real,
// simple and positive (then there are deg p of them in (0, bound)).
struct RealRoots {
  std::vector<std::pair<Q, Q>> roots;
  bool all_real_positive_simple = false;
};
RealRoots real_roots(const geom::Polynomial& p) {
  RealRoots r;
  if (p.degree() <= 0) {
    r.all_real_positive_simple = true;
    return r;
  }
  const Q b = geom::cauchy_bound(p);
  r.roots = geom::isolate_real_roots(p, Q(-b), b, fraction(1, 1 << 30));
  int positive = 0;
  for (const auto& iv : r.roots) positive += sgn(iv.first) >= 0 && sgn(iv.second) > 0 ? 1 : 0;
  r.all_real_positive_simple = positive == p.degree() && static_cast<int>(r.roots.size()) == p.degree() &&
                               p.sign_at(Q(0)) != 0;
  return r;
}

// Strict interlacing of the positive roots of p and q, either one first.
bool interlace(const geom::Polynomial& p, const geom::Polynomial& q) {
  const auto labels = merged_positive_roots(p, q);
  if (!labels) return false;
  for (std::size_t i = 0; i + 1 < labels->size(); ++i)
    if ((*labels)[i] == (*labels)[i + 1]) return false;
  return true;
}

Claim statement_3_6() {
  Claim c;
  c.id = "nik23.stmt3_6";
  c.source = kSourceB1 + ", §3, Statement 3.6";
  c.statement = "For stable P, Û = -U' and V̂ = -V' have only positive real roots, they interlace, and Û(0) > 0.";
  c.reading =
      "Û(x) = a2 - 2 a4 x + 3 a6 x^2 - ... and V̂(x) = a3 - 2 a5 x + ... (3.9). 'Only positive real roots' is read as: "
      "all roots real, simple and positive; 'interlace' as strict alternation of the two root lists. Decided exactly "
      "(Sturm sequences).";
  c.parameters = stable_space(4, 10);
  c.normalisation = "an = 1; stable polynomials drawn through their factors";
  c.evaluate = [](const Point& p) {
    const int n = degree_of(p);
    const Coefficients a = from_factors(n, p, 1);
    Evaluation e;
    e.hypothesis = truth(is_stable(a));
    const geom::Polynomial uh = Q(-1) * hermite_biehler(a, 0).derivative();
    const geom::Polynomial vh = Q(-1) * hermite_biehler(a, 1).derivative();
    const RealRoots ru = real_roots(uh), rv = real_roots(vh);
    const bool inter = interlace(uh, vh);
    e.conclusion = truth(ru.all_real_positive_simple && rv.all_real_positive_simple && inter && uh.sign_at(Q(0)) > 0);
    e.detail = describe(a) + ": Û = " + geom::to_string(uh, "x") + " (" + std::to_string(ru.roots.size()) +
               " real roots), V̂ = " + geom::to_string(vh, "x") + " (" + std::to_string(rv.roots.size()) +
               " real roots), interlacing: " + (inter ? "yes" : "no");
    e.witnesses.push_back(polynomial_witness("the stable polynomial", a));
    plot_plane(e, a, 0, 1, true);
    return e;
  };
  // Violated where Û(0) <= 0 or the roots of Û, V̂ stop being real, positive, interlacing.
  c.margin = [](const std::vector<double>& v) {
    const std::vector<double> a = from_factors(static_cast<int>(v[0]), v, 1);
    const FloatPoly uh = derivative(hermite_biehler(a, 0)), vh = derivative(hermite_biehler(a, 1));
    FloatPoly nu = uh, nv = vh;
    for (double& x : nu) x = -x;
    for (double& x : nv) x = -x;
    return -std::min(nu.empty() ? 1.0 : nu[0] / (std::abs(nu[0]) + 1e-300), interlacing_margin(nu, nv));
  };
  return c;
}

Claim statement_3_7() {
  Claim c;
  c.id = "nik23.stmt3_7";
  c.source = kSourceB1 + ", §3, Statement 3.7";
  c.statement = "If the (a0, a1) region is non-empty, all roots of da0/dx = 0 and of da1/dx = 0 are positive.";
  c.reading =
      "On the D-curve a0(x) = a2 x - a4 x^2 + ..., a1(x) = a3 x - a5 x^2 + ..., so da0/dx = Û and da1/dx = V̂; "
      "'all roots positive' is read as all roots real and positive.";
  c.parameters = stable_space(4, 10);
  c.normalisation = "an = 1; a2..an from stable polynomials (whose (a0, a1) point is in the region)";
  c.evaluate = [](const Point& p) {
    const int n = degree_of(p);
    Coefficients a = from_factors(n, p, 1);
    const PlaneRegion r = plane_region(a, 0, 1, false);
    Evaluation e;
    e.hypothesis = truth(!r.topology.empty);
    const geom::Polynomial da0 = r.dd.n1.derivative(), da1 = r.dd.n2.derivative();  // d is constant here
    const RealRoots r0 = real_roots(da0), r1 = real_roots(da1);
    e.conclusion = truth(r0.all_real_positive_simple && r1.all_real_positive_simple);
    e.detail = describe(a) + ": da0/dx ~ " + geom::to_string(da0, "x") + " has " + std::to_string(r0.roots.size()) +
               " of " + std::to_string(da0.degree()) + " roots real, da1/dx ~ " + geom::to_string(da1, "x") + " has " +
               std::to_string(r1.roots.size()) + " of " + std::to_string(da1.degree());
    e.witnesses.push_back(region_witness(r, a, 0, 1));
    plot_plane(e, a, 0, 1, true);
    return e;
  };
  // Violated where a root of da0/dx = Û or da1/dx = V̂ leaves the positive real axis.
  c.margin = [](const std::vector<double>& v) {
    const std::vector<double> a = from_factors(static_cast<int>(v[0]), v, 1);
    return -std::min(real_positive_roots_margin(derivative(hermite_biehler(a, 0))),
                     real_positive_roots_margin(derivative(hermite_biehler(a, 1))));
  };
  return c;
}

const bool registered = register_claim(statement_3_6()) && register_claim(statement_3_7());

}  // namespace
}  // namespace stabgeom::proofs::builtin::nik23_hermite_biehler
