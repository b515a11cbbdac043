#!/usr/bin/env python3
"""Does a sum-of-squares certificate prove Lemma 3.2's necessity at n = 8?

Issue 40's item 5 asks for sum-of-squares certificates, found by an SDP solver that Debian
packages (coinor-csdp) and rounded to exact rationals. The undecided part is
nik23.lemma3_2.necessary.fixed-degree at n = 8: stable(P) => stable(P-hat), P-hat =
sum floor(k/2) a_k s^(k - 2). This probe measures, before anything is built into stabgeom,
whether that route decides it:

1. Every stable P of degree n is, up to a positive factor, p0 + p1 with p_n = 1, p_(n+1) = 0
   and p_(k-1) = c_k s p_k + p_(k+1) for some c_1, ..., c_n > 0 (Routh's continued fraction;
   conversely every such P is stable). So a polynomial inequality of P's coefficients holds for
   every stable P when it holds for every c > 0. With --reversed, s^n P(1/s) (stable with P)
   is the continued fraction's instead: another polynomial in other c's.
2. P-hat is stable when its coefficients (positive here) and Liénard-Chipart's Hurwitz
   determinants Delta(d - 1), Delta(d - 3), ... of P-hat (d = n - 2) are positive. Each, in the
   c's, is a monomial times a form N(c) (sympy, exact).
3. N > 0 on c > 0 is certified when its coefficients are positive, or else when
   N = sum over a in {0, 1}^n of c^a m_a(c)^T Q_a m_a(c) + R(c) with each Q_a positive
   semidefinite and R's coefficients nonnegative and not all zero (substitute c = y^2: an even
   sum of squares). m_a runs over the half Newton polytope of N's terms of a's parity, pruned
   where a diagonal term can be matched by nothing; csdp finds the Q_a in floating point; they
   are rounded to rationals (denominators 10^4 ... 10^10), the linear constraints restored
   exactly (each Gram entry feeds one coefficient, so the orthogonal projection is per
   coefficient, Peyrl-Parrilo), and each Q_a checked exactly by an LDL^T factorisation.

  /usr/bin/python3 tools/probe_sos.py [--reversed] [N ...]      (default 6 7 8; about 60 s)

It needs Debian's python3-sympy, python3-numpy, python3-scipy and coinor-csdp, which the build
and the tests do not, and prints per degree and determinant: positive coefficients, certified
(exactly), or csdp's answer (primal infeasible: no certificate of that shape exists), or, where
csdp finds Gram matrices that no rounding makes exact, how many of their eigenvalues are below
1e-5 (a face of the cone that every solution lies on: the rounding then needs a facial
reduction first). It builds nothing into stabgeom.
"""
import itertools
import os
import subprocess
import sys
import tempfile
from fractions import Fraction

import numpy as np
import sympy as sp
from scipy.optimize import linprog

s = sp.Symbol("s")


def routh_polynomial(n):
    c = sp.symbols("c1:%d" % (n + 1), positive=True)
    p = [None] * (n + 2)
    p[n], p[n + 1] = sp.Integer(1), sp.Integer(0)
    for k in range(n, 0, -1):
        p[k - 1] = sp.expand(c[k - 1] * s * p[k] + p[k + 1])
    return c, sp.Poly(sp.expand(p[0] + p[1]), s)


def hurwitz_determinants(coeffs):  # coeffs a0 ... ad
    d = len(coeffs) - 1
    a = lambda i: coeffs[i] if 0 <= i <= d else 0
    m = sp.Matrix(d, d, lambda i, j: a(d - (2 * (j + 1) - (i + 1))))
    return [sp.expand(m[:k, :k].det(method="berkowitz")) for k in range(1, d + 1)]


def forms(n, reversed_=False):
    """(k, N) for Liénard-Chipart's Delta(k) of P-hat: its factors of more than one term."""
    c, p = routh_polynomial(n)
    a = [p.coeff_monomial(s**k) for k in range(n + 1)]
    if reversed_:
        a = a[::-1]
    h = [sp.floor(sp.Integer(k) / 2) * a[k] for k in range(2, n + 1)]
    d = len(h) - 1
    deltas = hurwitz_determinants(h)
    out = []
    for k in range(d - 1, 0, -2):
        for g, _ in sp.factor_list(deltas[k - 1])[1]:
            terms = sp.Poly(g, *c).terms()
            if len(terms) > 1:
                out.append((k, {m: int(v) for m, v in terms}))
    return out


def in_hull(point, points):
    a = np.array(points, dtype=float).T
    k = a.shape[1]
    r = linprog(np.zeros(k), A_eq=np.vstack([a, np.ones((1, k))]), b_eq=np.append(np.array(point, dtype=float), 1),
                bounds=[(0, None)] * k, method="highs")
    return r.status == 0


def psd(a):
    """Exact: is the symmetric rational matrix a positive semidefinite? (LDL^T)"""
    n = len(a)
    a = [row[:] for row in a]
    for k in range(n):
        p = a[k][k]
        if p < 0:
            return False
        if p == 0:
            if any(a[k][j] != 0 for j in range(k + 1, n)):
                return False
            continue
        for i in range(k + 1, n):
            f = a[i][k] / p
            if f:
                for j in range(k + 1, n):
                    a[i][j] -= f * a[k][j]
    return True


def certify(form):
    """'positive coefficients', 'certified (...)', or csdp's last line."""
    if all(v > 0 for v in form.values()):
        return "positive coefficients"
    nv = len(next(iter(form)))
    degree = sum(next(iter(form)))
    blocks = []
    for parity in sorted({tuple(x % 2 for x in m) for m in form}):
        if (degree - sum(parity)) % 2:
            continue
        support = [m for m in form if tuple(x % 2 for x in m) == parity]
        half = (degree - sum(parity)) // 2
        lo = [min((m[i] - parity[i]) // 2 for m in support) for i in range(nv)]
        hi = [max((m[i] - parity[i]) // 2 for m in support) for i in range(nv)]
        basis = [g for g in itertools.product(*[range(lo[i], hi[i] + 1) for i in range(nv)]) if sum(g) == half
                 and (tuple(parity[i] + 2 * g[i] for i in range(nv)) in form
                      or in_hull([parity[i] + 2 * g[i] for i in range(nv)], support))]
        while True:  # a diagonal term that nothing else can match has a zero row
            cross = {tuple(parity[k] + x[k] + y[k] for k in range(nv)) for i, x in enumerate(basis) for y in basis[i + 1:]}
            kept = [g for g in basis if form.get(tuple(parity[k] + 2 * g[k] for k in range(nv)), 0) > 0
                    or tuple(parity[k] + 2 * g[k] for k in range(nv)) in cross]
            if len(kept) == len(basis):
                break
            basis = kept
        if basis:
            blocks.append((parity, basis))
    index = {}
    for m in form:
        index.setdefault(m, len(index))
    entries = []  # (coefficient, block, i, j)
    for b, (parity, basis) in enumerate(blocks):
        for i, x in enumerate(basis):
            for j in range(i, len(basis)):
                m = tuple(parity[k] + x[k] + basis[j][k] for k in range(nv))
                entries.append((index.setdefault(m, len(index)), b + 1, i + 1, j + 1))
    slack = list(index)  # R may take any coefficient that the blocks reach
    lp = len(blocks) + 1
    entries += [(index[m], lp, k + 1, k + 1) for k, m in enumerate(slack)]
    with tempfile.TemporaryDirectory() as tmp:
        problem, solution = os.path.join(tmp, "p.dat-s"), os.path.join(tmp, "p.sol")
        with open(problem, "w") as f:
            f.write("%d\n%d\n%s %d\n" % (len(index), lp, " ".join(str(len(b)) for _, b in blocks), -len(slack)))
            rhs = [0] * len(index)
            for m, v in form.items():
                rhs[index[m]] = v
            f.write(" ".join(str(v) for v in rhs) + "\n")
            for e in entries:
                f.write("%d %d %d %d 1\n" % (e[0] + 1, e[1], e[2], e[3]))
        run = subprocess.run(["csdp", problem, solution], capture_output=True, text=True)
        if run.returncode != 0:
            return "csdp (%d Gram rows in %d blocks): %s" % (sum(len(b) for _, b in blocks), len(blocks),
                                                            run.stdout.strip().splitlines()[-2])
        x = [np.zeros((len(b), len(b))) for _, b in blocks]
        r = np.zeros(len(slack))
        with open(solution) as f:
            f.readline()
            for line in f:
                mat, b, i, j, v = line.split()
                if mat != "2":
                    continue
                b, i, j, v = int(b), int(i) - 1, int(j) - 1, float(v)
                if b == lp:
                    r[i] = v
                else:
                    x[b - 1][i, j] = x[b - 1][j, i] = v
    for den in (10**4, 10**6, 10**8, 10**10):
        q = [[[Fraction(round(m[i, j] * den), den) for j in range(len(m))] for i in range(len(m))] for m in x]
        rr = [Fraction(round(v * den), den) for v in r]
        total = [Fraction(0)] * len(index)
        feeds = {}
        for (k, b, i, j) in entries:
            if b == lp:
                total[k] += rr[i - 1]
            else:
                total[k] += q[b - 1][i - 1][j - 1] * (1 if i == j else 2)
                feeds.setdefault(k, []).append((b - 1, i - 1, j - 1))
        target = [Fraction(0)] * len(index)
        for m, v in form.items():
            target[index[m]] = Fraction(v)
        for k in range(len(index)):
            e = target[k] - total[k]
            w = sum(1 if i == j else 2 for (_, i, j) in feeds.get(k, []))
            for (b, i, j) in feeds.get(k, []):
                q[b][i][j] += e / w
                if i != j:
                    q[b][j][i] += e / w
            if not w:  # slack is index's keys in order: its k-th is coefficient k
                rr[k] += e
        if all(v >= 0 for v in rr) and any(v > 0 for v in rr) and all(psd(m) for m in q):
            return "certified (exact, denominators %d, %d Gram rows in %d blocks)" % (den, sum(len(m) for m in q), len(q))
    small = sum(int((np.linalg.eigvalsh(m) < 1e-5).sum()) for m in x)
    return "csdp found Gram matrices (%d rows in %d blocks), but none rounded to an exact certificate: %d eigenvalues " \
           "below 1e-5" % (sum(len(m) for m in x), len(x), small)


def main():
    args = sys.argv[1:]
    reversed_ = "--reversed" in args
    for n in [int(a) for a in args if a != "--reversed"] or [6, 7, 8]:
        for k, form in forms(n, reversed_):
            print("n = %d, Delta(%d) of P-hat: %d terms of degree %d, %d negative: %s" % (
                n, k, len(form), sum(next(iter(form))), sum(1 for v in form.values() if v < 0), certify(form)), flush=True)


if __name__ == "__main__":
    main()
