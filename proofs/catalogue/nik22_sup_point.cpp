// nik22.sup-point and nik22.bounded: with the three leading coefficients fixed, the
// stability domain is bounded, and for odd n every coordinate is below the printed supremum.
#include "proofs/catalogue/common.hpp"

#include <cmath>

namespace stabgeom::proofs::builtin::nik22_sup_point {
namespace {

Z binomial(int m, int k) {
  Z b;
  mpz_bin_uiui(b.get_mpz_t(), static_cast<unsigned long>(m), static_cast<unsigned long>(k));
  return b;
}

Q power(const Q& q, int e) {
  Q r = 1;
  for (int i = 0; i < e; ++i) r *= q;
  return r;
}

// The printed suprema: max a(2k) = C(m, k) a(n-1) w^(m-k), max a(2k+1) = C(m, k) a(n) w^(m-k),
// m = (n-1)/2, w = 2 a(n-2) / ((n-1) a(n)); the coefficients of (a(n-1) + a(n) s)(s^2 + w)^m.
Coefficients printed_sup(const Coefficients& a) {
  const int n = static_cast<int>(a.size()) - 1, m = (n - 1) / 2;
  const Q w = 2 * a[static_cast<std::size_t>(n - 2)] / (Q(n - 1) * a[static_cast<std::size_t>(n)]);
  Coefficients s(static_cast<std::size_t>(n) + 1);
  for (int k = 0; k <= m; ++k) {
    s[static_cast<std::size_t>(2 * k)] = Q(binomial(m, k)) * a[static_cast<std::size_t>(n - 1)] * power(w, m - k);
    s[static_cast<std::size_t>(2 * k + 1)] = Q(binomial(m, k)) * a[static_cast<std::size_t>(n)] * power(w, m - k);
  }
  return s;
}

Claim sup_point() {
  Claim c;
  c.id = "nik22.sup-point";
  c.source = kSourceA + ", §1, Theorem";
  c.statement = "For odd n and fixed a(n-2), a(n-1), an > 0 the coordinates of the point given by the binomial "
                "formulas are the suprema of the coordinates over the stability domain; for n = 5: sup a0 = a3^2 a4 / "
                "(4 a5^2), sup a1 = a3^2 / (4 a5), sup a2 = a3 a4 / a5.";
  c.reading =
      "The binomial formulas, with the garbled binomial coefficient read as C((n-1)/2, k), are the coefficients of "
      "(a(n-1) + an s)(s^2 + w)^((n-1)/2), w = 2 a(n-2) / ((n-1) an) (the n = 5 case is printed separately and agrees). "
      "Checked: every stable P with those three leading coefficients has a(k) < the printed value for k <= n - 3 "
      "(the upper-bound half; that the bounds are approached is not checked here).";
  c.parameters = stable_space(3, 11);
  c.normalisation = "an = 1; stable polynomials of odd degree drawn through their factors";
  c.evaluate = [](const Point& p) {
    int n = degree_of(p);
    if (n % 2 == 0) --n;  // odd degrees only
    const Coefficients a = from_factors(n, p, 1);
    const Coefficients s = printed_sup(a);
    Evaluation e;
    e.hypothesis = truth(is_stable(a));
    e.conclusion = Truth::yes;
    e.detail = "n = " + std::to_string(n) + ", " + describe(a);
    for (int k = 0; k + 3 <= n; ++k) {
      const auto i = static_cast<std::size_t>(k);
      if (a[i] >= s[i]) {
        e.conclusion = Truth::no;
        e.detail += "; a" + std::to_string(k) + " = " + to_string(a[i]) + " >= printed sup " + to_string(s[i]);
      }
    }
    if (n == 5) {
      e.formulas.push_back({"sup a0 (n = 5)", "a3^2 a4 / (4 a5^2) = " + to_string(Q(a[3] * a[3] * a[4] / (4 * a[5] * a[5]))),
                            to_string(s[0]), a[3] * a[3] * a[4] / (4 * a[5] * a[5]) == s[0]});
      e.formulas.push_back({"sup a1 (n = 5)", "a3^2 / (4 a5) = " + to_string(Q(a[3] * a[3] / (4 * a[5]))),
                            to_string(s[1]), a[3] * a[3] / (4 * a[5]) == s[1]});
      e.formulas.push_back({"sup a2 (n = 5)", "a3 a4 / a5 = " + to_string(Q(a[3] * a[4] / a[5])), to_string(s[2]),
                            a[3] * a[4] / a[5] == s[2]});
      for (const auto& f : e.formulas)
        if (!f.equal) e.conclusion = Truth::no;
    }
    e.witnesses.push_back(polynomial_witness("the stable polynomial", a));
    plot_plane(e, a, 0, 1, true);
    e.witnesses.push_back(polynomial_witness("the polynomial of the printed suprema (on the boundary)", s));
    return e;
  };
  // The largest a(k) / printed sup a(k), k <= n - 3, minus 1.
  c.margin = [](const std::vector<double>& v) {
    int n = static_cast<int>(v[0]);
    if (n % 2 == 0) --n;
    const std::vector<double> a = from_factors(n, v, 1);
    const int m = (n - 1) / 2;
    const double w = 2 * a[static_cast<std::size_t>(n - 2)] / ((n - 1) * a[static_cast<std::size_t>(n)]);
    double best = -HUGE_VAL;
    for (int k = 0; k + 3 <= n; ++k) {
      const double lead = k % 2 == 0 ? a[static_cast<std::size_t>(n - 1)] : a[static_cast<std::size_t>(n)];
      const double sup = std::tgamma(m + 1) / (std::tgamma(k / 2 + 1) * std::tgamma(m - k / 2 + 1)) * lead *
                         std::pow(w, m - k / 2);
      best = std::max(best, a[static_cast<std::size_t>(k)] / sup - 1);
    }
    return best;
  };
  return c;
}

// |z| <= R for every root, R^2 = e1^2 + 2 e2 (see the proof), so |e_k| <= C(n, k) R^k.
Claim bounded() {
  Claim c;
  c.id = "nik22.bounded";
  c.source = kSourceA + ", §1";
  c.statement = "With the three leading coefficients fixed, the stability domain is a bounded set.";
  c.reading = "For every n: the set of (a0, ..., a(n-3)) making P stable, with a(n-2), a(n-1), an > 0 fixed, is "
              "bounded. Checked per instance against the explicit bound of the proof, exactly (squares compared).";
  c.parameters = stable_space(3, 10);
  c.normalisation = "an = 1; stable polynomials drawn through their factors";
  c.evaluate = [](const Point& p) {
    const int n = degree_of(p);
    const Coefficients a = from_factors(n, p, 1);
    const auto N = static_cast<std::size_t>(n);
    const Q e1 = a[N - 1] / a[N], e2 = a[N - 2] / a[N];
    const Q r2 = e1 * e1 + 2 * e2;
    Evaluation e;
    e.hypothesis = truth(is_stable(a));
    e.conclusion = Truth::yes;
    for (int k = 0; k + 3 <= n; ++k) {
      // a(k) / an = e(n-k); e(n-k)^2 <= C(n, n-k)^2 (R^2)^(n-k).
      const Q ek = a[static_cast<std::size_t>(k)] / a[N];
      const Q bound = Q(binomial(n, n - k) * binomial(n, n - k)) * power(r2, n - k);
      if (ek * ek > bound) e.conclusion = Truth::no;
    }
    e.detail = "n = " + std::to_string(n) + ", R^2 = e1^2 + 2 e2 = " + to_string(r2);
    e.witnesses.push_back(polynomial_witness("the stable polynomial", a));
    plot_plane(e, a, 0, 1, true);
    return e;
  };
  c.proof =
      "Let the roots be -alpha_i + j beta_i with alpha_i > 0 (stability). Then sum alpha_i = e1 = a(n-1)/an, so "
      "sum alpha_i^2 <= e1^2, and sum (alpha_i^2 - beta_i^2) = sum z_i^2 = e1^2 - 2 e2 with e2 = a(n-2)/an, so "
      "sum beta_i^2 <= 2 e2. Every |z_i|^2 <= sum (alpha^2 + beta^2) <= e1^2 + 2 e2 = R^2, and every coefficient "
      "a(k) = an e(n-k) satisfies |a(k)| <= an C(n, k) R^(n-k): the domain is bounded.";
  return c;
}

const bool registered = register_claim(sup_point()) && register_claim(bounded());

}  // namespace
}  // namespace stabgeom::proofs::builtin::nik22_sup_point
