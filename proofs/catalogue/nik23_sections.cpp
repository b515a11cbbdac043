// nik23.sec2a.disconnected and nik23.sec2b.nonconvex: two sections of the 3-D (a0, a1, a2)
// stability domain by planes.
#include "proofs/recheck.hpp"
#include "proofs/catalogue/common.hpp"

#include <algorithm>
#include <tuple>

#include "geom/roots.hpp"

namespace stabgeom::proofs::builtin::nik23_sections {
namespace {

// ---- §2 a): the plane -a0/A0 + a1/A1 + a2/A2 = 1, projected to (a1, a2) ----

// n = 5 as in Fig. 2a; a4 = a5 = 1 by the scaling (which maps A_k like a_k).
std::vector<Parameter> space_a() {
  return {positive("a3", 1, 16, 16), positive("A0", 1, 16, 16), positive("A1", 1, 16, 16), positive("A2", 1, 16, 16),
          fixed("a4", Q(1)), fixed("a5", Q(1))};
}

// P = a0 + a1 s + a2 s^2 + a3 s^3 + a4 s^4 + a5 s^5 with a0 = A0 (a1/A1 + a2/A2 - 1):
// p0 = -A0 + a3 s^3 + ..., p1 = A0/A1 + s, p2 = A0/A2 + s^2; coordinates (a1, a2).
geom::Section section_a(const Point& p) {
  const Q &a3 = p[0], &A0 = p[1], &A1 = p[2], &A2 = p[3], &a4 = p[4], &a5 = p[5];
  geom::Section s;
  s.p0 = geom::Polynomial({Q(-A0), Q(0), Q(0), a3, a4, a5});
  s.p1 = geom::Polynomial({Q(A0 / A1), Q(1)});
  s.p2 = geom::Polynomial({Q(A0 / A2), Q(0), Q(1)});
  s.k1_name = "a1";
  s.k2_name = "a2";
  return s;
}

std::string section_command(const geom::Section& s, const std::string& command = "region") {
  return recheck::section(command, s.p0.coefficients(), s.p1.coefficients(), s.p2.coefficients());
}

Claim sec2a() {
  Claim c;
  c.id = "nik23.sec2a.disconnected";
  c.source = kSourceB1 + ", §2 a), eq. (2.2)-(2.8), Fig. 2a";
  c.statement = "The section of the 3-D stability domain in (a0, a1, a2) by the plane -a0/A0 + a1/A1 + a2/A2 = 1 splits "
                "into at least two parts on both sides of the singular line a1 = a3 (A0/A2) - a5 (A0/A2)^2 + ..., an "
                "asymptote of two branches of the D-curve.";
  c.reading =
      "The text says 'it can be shown that stability subregions lie on both sides of this line, so the region consists "
      "of at least two parts': read as universal, for n = 5 as in Fig. 2a: whenever the section is not empty it has "
      "at least two components, with stable points on both sides of a1 = a1crit (the value of a1 = a3 x - a5 x^2 at "
      "x = A0 / A2, where the D-curve has its pole).";
  c.parameters = space_a();
  c.normalisation = "a4 = a5 = 1 (a(k), A(k) -> c lambda^k a(k), c lambda^k A(k))";
  c.evaluate = [](const Point& p) {
    const geom::Section s = section_a(p);
    const geom::ExactRegion r(s);
    const auto& t = r.topology();
    const Q x0 = p[3] == 0 ? Q(0) : Q(p[1] / p[3]);
    const Q crit = p[0] * x0 - p[5] * x0 * x0;  // a1 = a3 x - a5 x^2 at the pole x0
    bool left = false, right = false;
    for (const auto& w : t.component_witnesses) (w.first < crit ? left : right) = true;
    Evaluation e;
    e.hypothesis = truth(!t.empty);
    e.conclusion = truth(t.components >= 2 && left && right);
    e.detail = std::to_string(t.components) + " component(s) (exact); a1crit = " + to_string(crit) +
               (t.empty ? "" : std::string("; stable points ") + (left ? "left" : "") + (left && right ? " and " : "") +
                                   (right ? "right" : "") + " of it");
    e.witnesses.push_back({"the section", std::to_string(t.components) + " component(s)", section_command(s)});
    e.plot = s;
    for (const auto& w : t.component_witnesses) {
      const geom::Polynomial q = s.at(w.first, w.second);
      e.witnesses.push_back(polynomial_witness(
          "a stable point (a1, a2) = (" + to_string(w.first) + ", " + to_string(w.second) + ")",
          Coefficients(q.coefficients().begin(), q.coefficients().end())));
    }
    return e;
  };
  // Violated where the section has stable points on one side of a1crit only: the best
  // stability margin on each side (inner problems over boxes that hold every stable point:
  // a2 a5 < a3 a4 and a1 a4 < a2 a3 are necessary), so that the larger is positive and the
  // smaller negative.
  c.margin = [](const std::vector<double>& v) {
    const double a3 = v[0], A0 = v[1], A1 = v[2], A2 = v[3], a4 = v[4], a5 = v[5];
    const double x0 = A0 / A2, crit = a3 * x0 - a5 * x0 * x0;
    const double a2_max = a3 * a4 / a5, a1_max = a2_max * a3 / a4;
    auto stability = [&](double a1, double a2) {
      return -max_real_part(std::vector<double>{A0 * (a1 / A1 + a2 / A2 - 1), a1, a2, a3, a4, a5});
    };
    const double left = best_in_box(stability, 0, std::min(crit, a1_max), 0, a2_max);
    const double right = best_in_box(stability, std::max(crit, 0.0), a1_max, 0, a2_max);
    return std::min(std::max(left, right), -std::min(left, right));
  };
  return c;
}

// ---- §2 b): n = 5, the plane a1 = a2 a3 / (4 a4), coordinates (a0, a1) ----

std::vector<Parameter> space_b() { return {positive("a3", 1, 16, 16), fixed("a4", Q(1)), fixed("a5", Q(1))}; }

// a2 = 4 a4 a1 / a3: P = a0 + a1 (s + (4 a4 / a3) s^2) + a3 s^3 + a4 s^4 + a5 s^5.
geom::Section section_b(const Point& p) {
  const Q &a3 = p[0], &a4 = p[1], &a5 = p[2];
  geom::Section s;
  s.p0 = geom::Polynomial({Q(0), Q(0), Q(0), a3, a4, a5});
  s.p1 = geom::Polynomial({Q(1)});
  s.p2 = geom::Polynomial({Q(0), Q(1), Q(4 * a4 / a3)});
  s.k1_name = "a0";
  s.k2_name = "a1";
  return s;
}

const std::string kSourceB = kSourceB1 + ", §2 b), Fig. 2.2b";
const std::string kNormalisationB = "a4 = a5 = 1 (a(k) -> c lambda^k a(k)); a3 free";

Claim sec2b_nonconvex() {
  Claim c;
  c.id = "nik23.sec2b.nonconvex";
  c.source = kSourceB;
  c.statement = "n = 5: the section of the (a0, a1, a2) stability domain by the plane a1 = a2 a3 / (4 a4) is non-convex.";
  c.reading = "Decided exactly (curvature and corners of the boundary); the certificate is two stable points whose "
              "midpoint is unstable.";
  c.parameters = space_b();
  c.normalisation = kNormalisationB;
  c.evaluate = [](const Point& p) {
    const geom::Section s = section_b(p);
    const geom::ExactRegion r(s);
    const auto v = geom::decide_convexity(s, r.decomposition(), r.topology(), r.boundary());
    Evaluation e;
    e.hypothesis = truth(!r.topology().empty);
    e.conclusion = !v.convex;
    e.detail = v.reason + " (" + v.strength + ")";
    if (v.certificate) {
      auto at = [&](const geom::PointQ& q) {
        const geom::Polynomial poly = s.at(q.first, q.second);
        return Coefficients(poly.coefficients().begin(), poly.coefficients().end());
      };
      e.witnesses.push_back(polynomial_witness("stable point p", at(v.certificate->p)));
      e.plot = s;
      e.witnesses.push_back(polynomial_witness("stable point q", at(v.certificate->q)));
      e.witnesses.push_back(polynomial_witness("unstable midpoint", at(v.certificate->between)));
    }
    return e;
  };
  return c;
}

// The D-curve of the section: a1 = a3 x - a5 x^2, a0 = 3 a4 x^2 - (4 a4 a5 / a3) x^3.
struct CurveB {
  geom::DDecomposition dd;
  geom::Polynomial gx, gy;
};
CurveB curve_b(const Point& p) {
  CurveB c;
  c.dd = geom::decompose(section_b(p));
  std::tie(c.gx, c.gy) = geom::curve_velocity(c.dd);
  return c;
}

Claim sec2b_cusp() {
  Claim c;
  c.id = "nik23.sec2b.nonconvex.cusp";
  c.source = kSourceB;
  c.statement = "The section's D-curve has a cusp P1 (da0 = da1 = 0) at a0 = a3^2 a4 / (4 a5^2), a1 = a3^2 / (4 a5).";
  c.reading = "Exact: at x = a3 / (2 a5) both derivatives vanish and the curve point is the printed one.";
  c.parameters = space_b();
  c.normalisation = kNormalisationB;
  c.evaluate = [](const Point& p) {
    const CurveB cb = curve_b(p);
    const Q &a3 = p[0], &a4 = p[1], &a5 = p[2];
    const Q x = a3 / (2 * a5);
    const auto pt = cb.dd.curve_point(x);
    const Q a0 = a3 * a3 * a4 / (4 * a5 * a5), a1 = a3 * a3 / (4 * a5);
    Evaluation e;
    const bool singular = cb.gx.sign_at(x) == 0 && cb.gy.sign_at(x) == 0;
    e.formulas.push_back({"P1", "(" + to_string(a0) + ", " + to_string(a1) + ")",
                          pt ? "(" + to_string(pt->first) + ", " + to_string(pt->second) + ") at x = " + to_string(x) : "none",
                          pt && pt->first == a0 && pt->second == a1});
    e.conclusion = truth(singular && e.formulas.back().equal);
    e.detail = std::string("da0/dx and da1/dx ") + (singular ? "both vanish" : "do not both vanish") + " at x = a3 / (2 a5)";
    return e;
  };
  c.proof = "On the curve a1 = a3 x - a5 x^2 and a0 = a2 x - a4 x^2 with a2 = 4 a4 a1 / a3, i.e. a0 = 3 a4 x^2 - "
            "(4 a4 a5 / a3) x^3; da1/dx = a3 - 2 a5 x and da0/dx = 6 a4 x (1 - 2 a5 x / a3) vanish together at "
            "x = a3 / (2 a5), where a1 = a3^2 / (4 a5) and a0 = a3^2 a4 / (4 a5^2).";
  return c;
}

// The curve meets a0 = 0 (besides x = 0) where a0(x) = 0: x = 3 a3 / (4 a5).
Claim sec2b_p2(bool printed) {
  Claim c;
  c.id = printed ? "nik23.sec2b.nonconvex.p2" : "nik23.sec2b.nonconvex.p2.corrected";
  c.source = kSourceB;
  c.statement = printed ? "The boundary point P2 of the section on the a1 axis is a0 = 0, a1 = (a3 - a4) a4 / a5."
                        : "The boundary point P2 of the section on the a1 axis is a0 = 0, a1 = 3 a3^2 / (16 a5).";
  c.reading = "P2 is read as the point where the D-curve meets the a1 axis (a0 = 0, x > 0), the end of the region's "
              "edge along a0 = 0; computed exactly from the D-decomposition.";
  c.parameters = space_b();
  c.normalisation = kNormalisationB;
  c.evaluate = [printed](const Point& p) {
    const CurveB cb = curve_b(p);
    const Q &a3 = p[0], &a4 = p[1], &a5 = p[2];
    const Q claimed = printed ? Q((a3 - a4) * a4 / a5) : Q(3 * a3 * a3 / (16 * a5));
    // The curve meets a0 = 0 at the claimed a1 iff n1 and n2 - claimed d share a positive
    // root: exact, whatever the roots are.
    Evaluation e;
    const geom::Polynomial& n1 = cb.dd.n1;
    const geom::Polynomial common = geom::gcd(n1, cb.dd.n2 - claimed * cb.dd.d);
    const bool equal = common.degree() > 0 && !geom::isolate_positive_roots(common, fraction(1, 1 << 20)).empty();
    std::string computed;
    for (const auto& [lo, hi] : geom::isolate_positive_roots(n1, fraction(1, 1 << 20))) {
      const Q x = lo == hi ? lo : (lo + hi) / 2;
      if (const auto pt = cb.dd.curve_point(x))
        computed += (computed.empty() ? "" : ", ") + std::string("a1 ~ ") + std::to_string(to_double(pt->second)) +
                    " at x ~ " + std::to_string(to_double(x));
    }
    if (computed.empty()) computed = "none";
    e.formulas.push_back({"P2", "(0, " + to_string(claimed) + ")", computed + (equal ? " (exactly the printed point)" : ""),
                          equal});
    e.conclusion = truth(equal);
    e.detail = "the D-curve meets a0 = 0 at " + computed;
    e.witnesses.push_back({"the section's D-curve", "a0 = (" + geom::to_string(cb.dd.n1, "x") + ") / (" +
                               geom::to_string(cb.dd.d, "x") + "), a1 = (" + geom::to_string(cb.dd.n2, "x") + ") / (" +
                               geom::to_string(cb.dd.d, "x") + ")",
                           section_command(section_b(p), "curve")});
    e.plot = section_b(p);
    return e;
  };
  if (printed) {
    c.corrected_by = "nik23.sec2b.nonconvex.p2.corrected";
    c.fails_where = "everywhere except where (a3 - a4) a4 = 3 a3^2 / 16: the D-curve meets a0 = 0 at a1 = 3 a3^2 / (16 a5)";
  }
  else
    c.proof = "a0 = 3 a4 x^2 - (4 a4 a5 / a3) x^3 vanishes for x > 0 only at x = 3 a3 / (4 a5), where a1 = a3 x - a5 x^2 "
              "= 3 a3^2 / (16 a5). (Along a0 = 0 the section is stable iff the quartic a1 + (4 a4 a1 / a3) s + a3 s^2 "
              "+ a4 s^3 + a5 s^4 is, i.e. 0 < a1 < 3 a3^2 / (16 a5).)";
  return c;
}

const bool registered = register_claim(sec2a()) && register_claim(sec2b_nonconvex()) && register_claim(sec2b_cusp()) &&
                        register_claim(sec2b_p2(true)) && register_claim(sec2b_p2(false));

}  // namespace
}  // namespace stabgeom::proofs::builtin::nik23_sections
