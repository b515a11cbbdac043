// nik22.lemma3 (n <= 6) and nik23.thm3_1 (every n): the (a0, a1) region is convex.
#include "proofs/catalogue/common.hpp"

#include <cmath>

namespace stabgeom::proofs::builtin::convexity {
namespace {

Evaluation convexity_at(const Point& p) {
  const int n = degree_of(p);
  // A stable polynomial's a2..an: its (a0, a1) region is then not empty.
  const Coefficients a = from_factors(n, p, 1);
  const PlaneRegion r = plane_region(a, 0, 1, true);
  Evaluation e;
  const auto& v = r.convexity;
  e.conclusion = v.convex;
  e.detail = "n = " + std::to_string(n) + ", " + describe(a) + ": " + v.reason + " (" + v.strength + ")";
  e.witnesses.push_back(region_witness(r, a, 0, 1));
  plot_plane(e, a, 0, 1, false);
  if (v.certificate) {
    auto at = [&](const geom::PointQ& q) {
      Coefficients b = a;
      b[0] = q.first, b[1] = q.second;
      return b;
    };
    e.witnesses.push_back(polynomial_witness("stable point p", at(v.certificate->p)));
    e.witnesses.push_back(polynomial_witness("stable point q", at(v.certificate->q)));
    e.witnesses.push_back(polynomial_witness("unstable midpoint of p and q", at(v.certificate->between)));
  }
  return e;
}

Claim make(const std::string& id, const std::string& source, const std::string& statement, int max_n) {
  Claim c;
  c.id = id;
  c.source = source;
  c.statement = statement;
  c.reading =
      "For every P (an > 0) whose (a0, a1) region is not empty, that region is convex; decided exactly per instance "
      "(curvature sign of every boundary arc and turn at every corner). Instances are drawn from stable polynomials, "
      "whose (a0, a1) point lies in the region, so the region is never empty. Convexity at every degree, by the phase "
      "rate of a stable polynomial's factors (the vertex lemma for a difference alpha s + beta), is "
      "nik23.thm3_1.every-n: its step along a segment proved, and the phase-rate lemmas it uses "
      "(nik23.hb-phase.rate.every-n), the factorisation, the induction and the continuity of the roots argued; so a "
      "degree that no proof covers is argued through it where the proof store proves both.";
  c.parameters = stable_space(3, max_n);
  c.normalisation = "an = 1; a2..a(n-1) from a stable polynomial's factors (s + r), (s^2 + b s + c)";
  c.evaluate = convexity_at;
  // A convexity defect of the boundary arc x in (0, x*), x* the first positive return of
  // a0(x) to 0: how far the signed curvature goes against its sign at x -> 0+.
  c.margin = [](const std::vector<double>& v) {
    const int n = static_cast<int>(v[0]);
    const std::vector<double> a = from_factors(n, v, 1);
    auto eval = [&](std::size_t first, double x, int d) {  // d-th derivative of a0 or a1 (x)
      double sum = 0;
      for (std::size_t k = first, m = 1; k < a.size(); k += 2, ++m) {
        const double sign = (m % 2 == 1) ? 1 : -1, e = static_cast<double>(m);
        double coef = 1;
        for (int i = 0; i < d; ++i) coef *= (e - i);
        if (e - d >= 0) sum += sign * a[k] * coef * std::pow(x, e - d);
      }
      return sum;
    };
    double xstar = 0;
    for (int i = 1; i <= 4096 && xstar == 0; ++i) {
      const double x = std::ldexp(static_cast<double>(i), -8);
      if (eval(2, x, 0) <= 0) xstar = x;
    }
    if (xstar == 0) xstar = 16;
    double s0 = 0, worst = -HUGE_VAL;
    for (int i = 1; i < 64; ++i) {
      const double x = xstar * i / 64;
      const double u1 = eval(2, x, 1), v1 = eval(3, x, 1), u2 = eval(2, x, 2), v2 = eval(3, x, 2);
      const double speed = std::hypot(u1, v1);
      if (!(speed > 0)) continue;
      const double k = (u1 * v2 - v1 * u2) / (speed * speed * speed);
      if (s0 == 0) s0 = k > 0 ? 1 : -1;
      worst = std::max(worst, -s0 * k * xstar);
    }
    return worst;
  };
  return c;
}

// Convexity at every degree n >= 2 (the segment's difference alpha s + beta, the strict phase rate).
Form every_n() { return Form{"nik23.thm3_1.every-n", {}, 2}; }

const bool registered =
    register_claim([] {
      Claim c = make("nik22.lemma3", kSourceA + ", §6, Lemma 3", "For n <= 6 the (a0, a1) stability region is a convex set.", 6);
      c.forms = {{"nik23.thm3_1.fixed-degree"}, every_n()};  // at n = 3 ... 6, the degrees it covers
      return c;
    }()) &&
    register_claim([] {
      Claim c = make("nik23.thm3_1", kSourceB1 + ", §3, Theorem 3.1, Conclusions",
                     "For every n the (a0, a1) stability region is a convex set.", 10);
      c.forms = {every_n()};  // and nik23.thm3_1.fixed-degree, by the catalogue's naming
      return c;
    }());

}  // namespace
}  // namespace stabgeom::proofs::builtin::convexity
