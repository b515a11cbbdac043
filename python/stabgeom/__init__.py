"""stabgeom from Python: exact verification of claims about stability domains.

Every function runs one stabgeom command in this process (the extension ``_core``) and
returns what its ``--json`` prints, as Python objects:

- exact values (written in the JSON as ``"p/q"`` or ``"p"`` strings) arrive as
  ``fractions.Fraction``; nothing is rounded silently;
- a command that refuses its input raises ``stabgeom.InputError`` (a subclass of
  ``stabgeom.Error``) carrying the error id, the place (file, line and column for a claim
  file) and the reason, exactly as the command line prints them.

Coefficients and parameters are given as ``int``, ``fractions.Fraction`` or strings such as
``"1/10"``; a ``float`` is refused (it is not the number it was written as).

    >>> import stabgeom
    >>> stabgeom.hurwitz([1, 2, 3, 1])["stable"]
    True
"""

from __future__ import annotations

import json
import math
import numbers
import os
import re
import tempfile
from fractions import Fraction
from typing import Any, Iterable, Optional, Sequence, Union

from . import _core

__all__ = [
    "Error", "InputError", "ExpectationFailed", "TimeLimit", "Stopped", "InternalError",
    "hurwitz", "region", "section", "curve", "check", "verify", "prove", "run",
    "Region", "Curve",
]

Number = Union[int, Fraction, str]


class Error(Exception):
    """A stabgeom command did not give an answer.

    ``id`` is the error id of docs/errors.md (``bad-usage``, ``bad-claim-file``, ...),
    ``place`` where (an option, or ``FILE:LINE:COLUMN``), ``read`` what was read there,
    ``reason`` and ``expected`` the rest of the message; ``file``, ``line`` and ``column``
    are set when the place is a position in a file. ``exit_code`` is the command's."""

    def __init__(self, message: str, id: str = "", place: str = "", read: str = "", reason: str = "",
                 expected: str = "", exit_code: int = 2):
        super().__init__(message)
        self.message = message
        self.id = id
        self.place = place
        self.read = read
        self.reason = reason
        self.expected = expected
        self.exit_code = exit_code
        self.file: Optional[str] = None
        self.line: Optional[int] = None
        self.column: Optional[int] = None
        at = re.fullmatch(r"(.*):(\d+):(\d+)", place)
        if at:
            self.file, self.line, self.column = at.group(1), int(at.group(2)), int(at.group(3))


class InputError(Error):
    """Bad input (exit code 2): a malformed claim, a degenerate polynomial, a bad option."""


class ExpectationFailed(Error):
    """``check(..., expect=...)``: the evaluation did not match (exit code 1)."""


class TimeLimit(Error):
    """The time limit (``seconds=``) came before an answer (exit code 3)."""


class Stopped(Error):
    """The command was stopped by SIGINT or SIGTERM (exit code 130 or 143)."""


class InternalError(Error):
    """A bug, or a library's limit (exit code 70)."""


_MESSAGE = re.compile(r"^stabgeom: (?:(?P<place>.*?): )?(?P<reason>.*?)(?: \(read \"(?P<read>.*)\"; expected (?P<expected>.*)\))? \[(?P<id>[a-z0-9-]+)\]$")


def _error(code: int, err: str) -> Error:
    lines = [l for l in err.splitlines() if l.strip()]
    message = lines[-1] if lines else "stabgeom: exit code %d" % code
    kind = {1: ExpectationFailed, 3: TimeLimit, 70: InternalError, 130: Stopped, 143: Stopped}.get(code, InputError)
    m = _MESSAGE.match(message)
    if not m:
        return kind(message, exit_code=code)
    return kind(message, id=m.group("id"), place=m.group("place") or "", read=m.group("read") or "",
                reason=m.group("reason"), expected=m.group("expected") or "", exit_code=code)


_EXACT = re.compile(r"^-?[0-9]+(/[0-9]+)?$")


def _exact(value: Any) -> Any:
    """The JSON of a command with every exact number as a Fraction."""
    if isinstance(value, str):
        return Fraction(value) if _EXACT.match(value) else value
    if isinstance(value, list):
        return [_exact(v) for v in value]
    if isinstance(value, dict):
        return {k: _exact(v) for k, v in value.items()}
    return value


def run(*args: str, ok: Iterable[int] = (0,)) -> tuple[int, str]:
    """Runs ``stabgeom ARGS...`` in this process; returns (exit code, stdout). An exit
    code outside ``ok`` raises the matching ``stabgeom.Error``."""
    for a in args:
        if not isinstance(a, str):
            raise InputError("stabgeom: an argument is not a string: %r" % (a,), id="bad-usage", exit_code=2)
    code, out, err = _core.run(list(args))
    if code not in ok:
        raise _error(code, err)
    return code, out


def _json(command: str, *args: str, ok: Iterable[int] = (0,)) -> Any:
    # --json right after the command: positional words may follow "--" (hurwitz).
    return _exact(json.loads(run(command, "--json", *args, ok=ok)[1]))


def _number(x: Any, what: str) -> str:
    """An exact number as the command line reads it; refuses floats, NaN and other types."""
    if isinstance(x, bool):
        raise InputError("stabgeom: %s: a bool is not a number (read %r)" % (what, x), id="bad-usage", place=what)
    if isinstance(x, numbers.Integral):
        return str(int(x))
    if isinstance(x, Fraction):
        return str(x.numerator) if x.denominator == 1 else "%d/%d" % (x.numerator, x.denominator)
    if isinstance(x, float):
        kind = "NaN" if math.isnan(x) else "an infinity" if math.isinf(x) else "a float"
        raise InputError("stabgeom: %s: %s is not an exact number (read %r; expected an int, a Fraction or a "
                         "string such as \"1/10\") [bad-usage]" % (what, kind, x), id="bad-usage", place=what,
                         read=repr(x))
    if isinstance(x, str):
        if not x.strip():
            raise InputError("stabgeom: %s: an empty number [bad-usage]" % what, id="bad-usage", place=what)
        return x.strip()
    raise InputError("stabgeom: %s: not a number (read %r of type %s; expected an int, a Fraction or a string) "
                     "[bad-usage]" % (what, x, type(x).__name__), id="bad-usage", place=what, read=repr(x))


def _coeffs(coeffs: Sequence[Any], what: str = "coeffs", free: bool = False) -> list[str]:
    if isinstance(coeffs, (str, bytes)) or not isinstance(coeffs, Iterable):
        raise InputError("stabgeom: %s: not a list of coefficients (read %r) [bad-usage]" % (what, coeffs),
                         id="bad-usage", place=what)
    out = []
    for k, c in enumerate(coeffs):
        out.append("_" if free and (c is None or c == "_") else _number(c, "%s[%d]" % (what, k)))
    return out


def hurwitz(coeffs: Sequence[Number], gamma: str = "hurwitz") -> dict:
    """Root counts of c0 + c1 s + ... + cn s^n (ascending ``coeffs``), decided exactly:
    ``stable``, ``lhp`` / ``axis`` / ``rhp`` (for a Γ other than the imaginary axis: inside,
    on and outside Γ), ``degree``, ``polynomial``, ``method``."""
    return _json("hurwitz", "--gamma", gamma, "--", *_coeffs(coeffs))


class Region:
    """``stabgeom region``'s answer for a plane or a section: ``empty``, ``components``,
    ``bounded``, ``unbounded``, ``convex``, ``certificate``, ``bbox``, ``area`` (exact
    Fractions where the JSON is exact), ``extremes`` (the plotted window ``view``),
    ``polygons`` (exact vertices) and ``boundary`` (the same as NumPy arrays of shape
    (m, 2), for plotting). ``json`` holds the whole answer. In a notebook the object
    shows as the command's SVG plot."""

    def __init__(self, args: list[str], data: dict):
        self._args = args
        self.json = data
        for key in ("empty", "components", "bounded", "unbounded", "convex", "convexity", "certificate", "bbox",
                    "area", "view", "section", "gamma", "gamma_region", "polygons"):
            setattr(self, key, data.get(key))
        self.extremes = data.get("bbox")
        self.plane = (data["section"]["k1"], data["section"]["k2"]) if data.get("section") else None

    @property
    def boundary(self) -> list:
        """The loops of every bounded component's polygon (vertices exactly on the
        boundary, rounded to doubles for plotting), each a NumPy array of shape (m, 2)."""
        import numpy as np
        return [np.array(loop, dtype=float) for polygon in self.polygons or [] if polygon
                for loop in polygon.get("boundary_approx", [])]

    def svg(self) -> str:
        """The plot stabgeom draws (``region --svg``), as SVG text."""
        with tempfile.TemporaryDirectory(prefix="stabgeom-py-") as d:
            path = os.path.join(d, "plot.svg")
            run(*self._args, "--svg", path)
            with open(path, encoding="utf-8") as f:
                return f.read()

    def _repr_svg_(self) -> str:
        return self.svg()

    def __repr__(self) -> str:
        what = "empty" if self.empty else "%s component(s), %s, %s" % (
            self.components, "bounded" if self.bounded else "unbounded",
            "convex" if self.convex else "not convex" if self.convex is False else "convexity undecided")
        return "<stabgeom.Region %s>" % what


def _section_args(plane=None, coeffs=None, section=None, gamma="hurwitz", window=None, grid=None, seed=None):
    args = []
    if section is not None:
        if plane is not None or coeffs is not None:
            raise InputError("stabgeom: section: give plane= and coeffs=, or section=, not both [bad-usage]",
                             id="bad-usage", place="section")
        spec = section if isinstance(section, str) else \
            ";".join(",".join(_coeffs(p, "section[%d]" % k)) for k, p in enumerate(section))
        args += ["--section", spec]
    else:
        if plane is None or coeffs is None:
            raise InputError("stabgeom: region: plane= and coeffs= are needed [bad-usage]", id="bad-usage",
                             place="plane")
        p = plane if isinstance(plane, str) else ",".join(plane)
        args += ["--plane", p, "--coeffs", ",".join(_coeffs(coeffs, free=True))]
    args += ["--gamma", gamma]
    if window is not None:
        if len(window) != 4:
            raise InputError("stabgeom: window: four numbers k1min, k1max, k2min, k2max [bad-usage]",
                             id="bad-usage", place="window")
        args += ["--window", ",".join(_number(w, "window[%d]" % k) for k, w in enumerate(window))]
    if grid is not None:
        args += ["--grid", str(int(grid))]
    if seed is not None:
        args += ["--seed", str(int(seed))]
    return args


def region(plane: Union[str, Sequence[str], None] = None, coeffs: Optional[Sequence[Any]] = None,
           gamma: str = "hurwitz", window: Optional[Sequence[Number]] = None, grid: Optional[int] = None,
           seed: Optional[int] = None, section=None) -> Region:
    """The stability region in the plane of two coefficients: ``region(plane=("a0", "a1"),
    coeffs=[None, None, 1])`` (``None`` or ``"_"`` at the plane's indices), or in a section
    ``section=(p0, p1, p2)`` (P = p0 + k1 p1 + k2 p2). ``gamma``: ``hurwitz``,
    ``shift:SIGMA``, ``sector:MU`` or ``disc:C,R``; ``window``: the plotted window."""
    args = ["region"] + _section_args(plane, coeffs, section, gamma, window, grid, seed)
    return Region(args, _json(args[0], "--boundary-points", *args[1:]))


def section(p0: Sequence[Number], p1: Sequence[Number], p2: Sequence[Number], gamma: str = "hurwitz",
            window: Optional[Sequence[Number]] = None, grid: Optional[int] = None, seed: Optional[int] = None) -> Region:
    """The region of the section P = p0 + k1 p1 + k2 p2 (ascending coefficient lists)."""
    return region(section=(p0, p1, p2), gamma=gamma, window=window, grid=grid, seed=seed)


class Curve:
    """``stabgeom curve``'s exact analysis of the D-curve: ``self_intersections``,
    ``overlap``, ``cusps``, ``inflections``, tangents, ``poles``, ``strength``; ``json``
    holds the whole answer."""

    def __init__(self, data: dict):
        self.json = data
        for key, value in data.items():
            setattr(self, key, value)

    def __repr__(self) -> str:
        return "<stabgeom.Curve %d self-intersection(s), %d cusp(s)>" % (
            len(self.json.get("self_intersections") or []), len(self.json.get("cusps") or []))


def curve(plane: Union[str, Sequence[str], None] = None, coeffs: Optional[Sequence[Any]] = None,
          gamma: str = "hurwitz", section=None) -> Curve:
    """The D-curve of a plane or a section, analysed exactly (``stabgeom curve --json``)."""
    return Curve(_json("curve", *_section_args(plane, coeffs, section, gamma)))


def _params(params) -> str:
    if isinstance(params, str):
        return params
    return ",".join("%s=%s" % (k, _number(v, "params[%s]" % k)) for k, v in params.items())


def check(path_or_text: str, params: Union[dict, str, None] = None, seed: int = 1, budget: Optional[int] = None,
          prove: bool = True) -> dict:
    """A claim judged or evaluated: a built-in claim id with ``params`` (one point, as
    ``stabgeom check ID --params``), or a claim file, by path or as its TOML text (judged
    as ``stabgeom check FILE``). Returns the command's JSON."""
    if not isinstance(path_or_text, str):
        raise InputError("stabgeom: check: a claim id, a path or a claim text is needed (read %r) [bad-usage]"
                         % (path_or_text,), id="bad-usage", place="check")
    if params is not None:
        return _json("check", path_or_text, "--params", _params(params), ok=(0, 1))
    options = ["--seed", str(int(seed))] + (["--budget", str(int(budget))] if budget is not None else []) + \
        ([] if prove else ["--no-prove"])
    if "\n" in path_or_text or "=" in path_or_text and not os.path.exists(path_or_text):
        with tempfile.TemporaryDirectory(prefix="stabgeom-py-") as d:
            path = os.path.join(d, "claim.toml")
            with open(path, "w", encoding="utf-8") as f:
                f.write(path_or_text)
            return _json("check", path, *options, ok=(0, 1, 3))
    return _json("check", path_or_text, *options, ok=(0, 1, 3))


def _ids(ids) -> list[str]:
    if isinstance(ids, str):
        return [ids]
    ids = list(ids)
    for i in ids:
        if not isinstance(i, str):
            raise InputError("stabgeom: ids: a claim id is a string (read %r) [bad-usage]" % (i,), id="bad-usage",
                             place="ids")
    return ids


def verify(ids: Union[str, Sequence[str], None] = None, seed: int = 1, budget: int = 200, claims: Optional[str] = None,
           prove: Optional[bool] = None, all: bool = False) -> dict:
    """Claims judged (``stabgeom verify --json``): refuted (with certificate), confirmed
    (with its strength) or inconclusive. ``claims``: a claim file; ``prove=False``:
    sampling alone."""
    args = ["verify"] + (_ids(ids) if ids else []) + ["--seed", str(int(seed)), "--budget", str(int(budget))]
    if all:
        args.append("--all")
    if claims is not None:
        args += ["--claims", claims]
    if prove is not None:
        args.append("--prove" if prove else "--no-prove")
    return _json(*args)


def prove(ids: Union[str, Sequence[str], None] = None, timeout: Optional[float] = None, backend: str = "all",
          prove_effort: Optional[int] = None, all: bool = False) -> dict:
    """Claims given to the decision procedures (``stabgeom prove --json``)."""
    args = ["prove"] + (_ids(ids) if ids else []) + ["--backend", backend]
    if all:
        args.append("--all")
    if timeout is not None:
        args += ["--timeout", repr(float(timeout))]
    if prove_effort is not None:
        args += ["--prove-effort", str(int(prove_effort))]
    return _json(*args)
