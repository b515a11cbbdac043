"""Drawing stabgeom's answers on Matplotlib axes.

    >>> import matplotlib.pyplot as plt, stabgeom, stabgeom.plot
    >>> r = stabgeom.region(plane=("a0", "a1"), coeffs=[None, None, 1])
    >>> fig, ax = plt.subplots(); stabgeom.plot.region(ax, r)
"""

from __future__ import annotations

from fractions import Fraction

from . import Region, hurwitz


def _polynomial(r: Region, k1: Fraction, k2: Fraction) -> list[Fraction]:
    s = r.section
    n = max(len(s["p0"]), len(s["p1"]), len(s["p2"]))
    at = lambda p, i: p[i] if i < len(p) else Fraction(0)
    return [at(s["p0"], i) + k1 * at(s["p1"], i) + k2 * at(s["p2"], i) for i in range(n)]


def region(ax, r: Region, grid: int = 48, color: str = "#9ecae1", witnesses: bool = True):
    """Draws the region on ``ax`` within its window (``r.view``): the exact polygons of a
    bounded region, filled; otherwise the stable points of a ``grid`` x ``grid`` lattice,
    each decided exactly by ``stabgeom.hurwitz`` (a picture, not a decision); the
    witnesses of the components as dots. Returns ``ax``."""
    (x0, x1), (y0, y1) = r.view["k1"], r.view["k2"]
    rings = r.boundary
    if rings:
        for ring in rings:
            ax.fill(ring[:, 0], ring[:, 1], color=color, edgecolor="#3182bd", linewidth=1)
    elif not r.empty:
        xs, ys = [], []
        for j in range(grid):
            for i in range(grid):
                k1 = x0 + (x1 - x0) * Fraction(2 * i + 1, 2 * grid)
                k2 = y0 + (y1 - y0) * Fraction(2 * j + 1, 2 * grid)
                p = _polynomial(r, k1, k2)
                while len(p) > 1 and p[-1] == 0:
                    p.pop()
                if len(p) > 1 and hurwitz(p, gamma=r.gamma)["stable"]:
                    xs.append(float(k1))
                    ys.append(float(k2))
        size = (72.0 * 4 / grid) ** 2
        ax.scatter(xs, ys, s=size, marker="s", color=color, linewidths=0)
    if witnesses and r.certificate and r.certificate.get("components"):
        pts = [c["point"] for c in r.certificate["components"]]
        ax.plot([float(p[0]) for p in pts], [float(p[1]) for p in pts], "o", color="#08519c")
    ax.set_xlim(float(x0), float(x1))
    ax.set_ylim(float(y0), float(y1))
    if r.plane:
        ax.set_xlabel(r.plane[0])
        ax.set_ylabel(r.plane[1])
    return ax
