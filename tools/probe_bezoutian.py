#!/usr/bin/env python3
"""Is Hermite's Bezoutian the certificate that the undecided phase forms lack?

Issue 40's item 5 asks for certificates where the decision procedures give none. For
P(s) = U(s^2) + s V(s^2) of degree n with a_n = 1 (U(x) = a0 - a2 x + a4 x^2 - ...,
V(x) = a1 - a3 x + ...), the Bezoutian kernel

    B(x, y) = -(U(x) V(y) - U(y) V(x)) / (x - y) = v(x)^T B v(y),  v(x) = (1, x, x^2, ...)

has B(x, x) = V'U - VU' = W(x), the numerator of the Hermite-Biehler curve's phase rate
(nik23.hb-phase.monotone.fixed-degree asks W(x) > 0 for x > 0, undecided by z3 at n = 7, 8).
If the trailing principal minors of the matrix B are Hurwitz determinants of P, then a
stable P (every Hurwitz determinant positive) has B positive definite (Sylvester), and
W(x) = v(x)^T B v(x) > 0 at every real x: a certificate that needs no decision procedure,
only exact polynomial identities and the signs that `stable` already states. This probe
checks the identities symbolically (sympy, exact over Q[a0, ..., a(n-1)]) for each degree:

  python3 tools/probe_bezoutian.py [N ...]      (default 3 ... 8; about 25 s)

(It needs Debian's python3-sympy, which the build and the tests do not.)

and prints, per degree, whether W = v^T B v holds identically and which Hurwitz
determinant each trailing minor of B equals (or "none"). It builds nothing into stabgeom.
"""
import sys

import sympy as sp

x, y = sp.symbols("x y")


def hurwitz_determinants(c):
    """Delta_1 ... Delta_n of P with ascending coefficients c (c[n] = 1)."""
    n = len(c) - 1

    def a(k):  # the coefficient of s^(n - k)
        return c[n - k] if 0 <= k <= n else 0

    H = sp.Matrix(n, n, lambda i, j: a(2 * j - i + 1))
    return [sp.expand(H[:k, :k].det()) for k in range(1, n + 1)]


def hermite_biehler(c):
    n = len(c) - 1
    U = sum((-1) ** (k // 2) * c[k] * x ** (k // 2) for k in range(0, n + 1, 2))
    V = sum((-1) ** (k // 2) * c[k] * x ** (k // 2) for k in range(1, n + 1, 2))
    return sp.expand(U), sp.expand(V)


def bezout_matrix(U, V):
    kernel = sp.Poly(sp.expand(-sp.cancel((U * V.subs(x, y) - U.subs(x, y) * V) / (x - y))), x, y)
    m = max(kernel.degree(x), kernel.degree(y)) + 1
    return sp.Matrix(m, m, lambda i, j: kernel.coeff_monomial(x**i * y**j))


def probe(n):
    a = sp.symbols("a0:%d" % n)
    c = list(a) + [1]
    U, V = hermite_biehler(c)
    W = sp.expand(sp.diff(V, x) * U - V * sp.diff(U, x))
    B = bezout_matrix(U, V)
    m = B.shape[0]
    v = sp.Matrix([x**i for i in range(m)])
    identity = sp.expand((v.T * B * v)[0] - W) == 0
    deltas = hurwitz_determinants(c)
    minors = []
    for k in range(1, m + 1):
        d = sp.expand(B[m - k :, m - k :].det())
        same = [i + 1 for i, h in enumerate(deltas) if sp.expand(d - h) == 0]
        minors.append("Delta_%d" % same[0] if same else "none")
    return identity, m, minors


def main():
    degrees = [int(a) for a in sys.argv[1:]] or list(range(3, 9))
    print("| n | W = v^T B v | size of B | trailing minors of B (1x1, 2x2, ...) |")
    print("|---|---|---|---|")
    for n in degrees:
        identity, m, minors = probe(n)
        print("| %d | %s | %d | %s |" % (n, "yes" if identity else "no", m, ", ".join(minors)))


if __name__ == "__main__":
    main()
