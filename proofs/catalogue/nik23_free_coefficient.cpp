// nik23.free-coefficient: the stability region in the complex plane of the free
// coefficient a0 (a1..an real and fixed) is convex.
#include "proofs/catalogue/common.hpp"

#include <algorithm>
#include <complex>

namespace stabgeom::proofs::builtin::nik23_free_coefficient {
namespace {

constexpr int kMaxN = 8;
// After n and the factor parameters: the two points and the position between them.
constexpr std::size_t kU1 = 2 + 2 * (kMaxN / 2), kV1 = kU1 + 1, kU2 = kU1 + 2, kV2 = kU1 + 3, kT = kU1 + 4;

// |z + Q(s)|^2 on the real axis continued: (u + Q(s))^2 + v^2, a real polynomial of degree
// 2n whose roots are those of z + Q(s) and their conjugates. So z + Q(s) is Hurwitz iff
// this real polynomial is, and the exact Hurwitz test decides the complex case.
Coefficients modulus_squared(const Coefficients& q, const Q& u, const Q& v) {
  geom::Polynomial p(q);
  p = p + geom::Polynomial({u});
  const geom::Polynomial r = p * p + geom::Polynomial({v * v});
  return Coefficients(r.coefficients().begin(), r.coefficients().end());
}

const char* const kProof =
    "Let z1, z2 be stable, Pk(s) = zk + Q(s), and suppose some Pt = P1 + t (z2 - z1), 0 < t < 1, is not Hurwitz. "
    "The degree and leading coefficient stay fixed, so the roots move continuously in t and some Pt* has a root "
    "j w on the imaginary axis: P1(jw) = -t* c and P2(jw) = (1 - t*) c with c = z2 - z1. Put h1(w) = P1(jw) / c "
    "and h2 = h1 + 1: at w they are real, h1 < 0 < h2, and they share the imaginary part y(w) = 0. For a Hurwitz "
    "polynomial the argument of P(jw) is strictly increasing (d arg / dw = sum of -Re sk / |jw - sk|^2 > 0 over the "
    "roots sk), and dividing by the constant c does not change that. At a real value x != 0 the derivative of the "
    "argument is x y' / x^2, so h1 (x < 0) needs y'(w) < 0 and h2 (x > 0) needs y'(w) > 0: a contradiction. So every "
    "Pt is Hurwitz and the region is convex (the complex case of Rantzer's convex directions: a constant is one). "
    "The argument holds for every n and even for complex a1..an.";

Evaluation evaluate(const Point& p) {
  const int n = degree_of(p);
  // Q = P - P(0) for a stable monic P, so that z = P(0) is stable and the region is not empty.
  Coefficients q = from_factors(n, p, 1);
  const Q scale = q[0];
  q[0] = 0;
  const Q u1 = scale * p[kU1], v1 = scale * p[kV1], u2 = scale * p[kU2], v2 = scale * p[kV2];
  const Q ut = u1 + p[kT] * (u2 - u1), vt = v1 + p[kT] * (v2 - v1);
  const Coefficients r1 = modulus_squared(q, u1, v1), r2 = modulus_squared(q, u2, v2), rt = modulus_squared(q, ut, vt);
  Evaluation e;
  const bool s1 = is_stable(r1), s2 = is_stable(r2);
  e.hypothesis = truth(s1 && s2);
  e.conclusion = truth(is_stable(rt));
  auto z = [](const Q& u, const Q& v) { return to_string(u) + (sgn(v) < 0 ? " - " : " + ") + to_string(abs(v)) + " i"; };
  e.detail = "n = " + std::to_string(n) + ", Q = " + geom::to_string(geom::Polynomial(q)) + "; z1 = " + z(u1, v1) +
             (s1 ? " stable" : " unstable") + ", z2 = " + z(u2, v2) + (s2 ? " stable" : " unstable") + ", z = " +
             z(ut, vt) + (e.conclusion == Truth::yes ? " stable" : " unstable") +
             " (exact: Hurwitz test of (u + Q)^2 + v^2)";
  e.witnesses.push_back(polynomial_witness("|z1 + Q|^2, Hurwitz iff z1 + Q is", r1));
  e.witnesses.push_back(polynomial_witness("|z2 + Q|^2, Hurwitz iff z2 + Q is", r2));
  e.witnesses.push_back(polynomial_witness("|z + Q|^2 at z = z1 + t (z2 - z1), Hurwitz iff z + Q is", rt));
  return e;
}

// The largest real part of the roots of z + Q(s) (complex coefficients, Eigen).
double max_real_part_complex(const std::vector<double>& q, double u, double v) {
  std::vector<std::complex<double>> a(q.begin(), q.end());
  a[0] += std::complex<double>(u, v);
  return max_real_part(a);
}

Claim make() {
  Claim c;
  c.id = "nik23.free-coefficient";
  c.source = kSourceB1 + ", §2 (citing [11])";
  c.statement =
      "The stability region in the complex plane of the free coefficient a0 (the other coefficients fixed, real) is "
      "a convex set.";
  c.reading =
      "P(s) = z + Q(s), Q real with Q(0) = 0, z = u + i v complex: the set of z for which P is Hurwitz (every root in "
      "Re s < 0) is convex. Checked on the defining property: for stable z1, z2 and t in [0, 1], z1 + t (z2 - z1) is "
      "stable. A complex P is Hurwitz iff the real polynomial P(s) conj(P)(s) = (u + Q(s))^2 + v^2 is, so every check "
      "is an exact Hurwitz test over Q.";
  c.parameters = stable_space(1, kMaxN);
  c.parameters.push_back({"u1", Q(-1), Q(3), true});
  c.parameters.push_back({"v1", Q(-2), Q(2), true});
  c.parameters.push_back({"u2", Q(-1), Q(3), true});
  c.parameters.push_back({"v2", Q(-2), Q(2), true});
  c.parameters.push_back({"t", Q(0), Q(1), true, false, {fraction(1, 2)}});
  c.normalisation =
      "an = 1; Q = P - P(0) for a stable monic P given by its factors, so that z = P(0) is in the region; z1 = P(0) "
      "(u1 + i v1), z2 = P(0) (u2 + i v2)";
  c.evaluate = evaluate;
  // Violated when both ends are stable and the point between them is not: the smallest of
  // the three stability distances (largest real parts, with signs), in units of the roots.
  c.margin = [](const std::vector<double>& v) {
    const int n = static_cast<int>(v[0]);
    std::vector<double> q = from_factors(n, v, 1);
    const double scale = q[0];
    q[0] = 0;
    const double u1 = scale * v[kU1], v1 = scale * v[kV1], u2 = scale * v[kU2], v2 = scale * v[kV2], t = v[kT];
    return std::min({-max_real_part_complex(q, u1, v1), -max_real_part_complex(q, u2, v2),
                     max_real_part_complex(q, u1 + t * (u2 - u1), v1 + t * (v2 - v1))});
  };
  c.proof = kProof;
  return c;
}

const bool registered = register_claim(make());

}  // namespace
}  // namespace stabgeom::proofs::builtin::nik23_free_coefficient
