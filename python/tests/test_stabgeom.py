"""The Python module against the command line it wraps (issue 41): the same answers, exact
values as Fractions, bad input as stabgeom.Error, never a crash or a silent float."""

import json
import math
import os
import subprocess
from fractions import Fraction

import pytest

import stabgeom

EXE = os.environ.get("STABGEOM_EXE", "stabgeom")
EXAMPLES = os.environ.get("STABGEOM_EXAMPLES", os.path.join(os.path.dirname(__file__), "..", "..", "examples"))


def cli_json(command, *args):
    return json.loads(subprocess.run([EXE, command, "--json", *args], check=True, capture_output=True, text=True).stdout)


def test_hurwitz_counts_roots_exactly():
    r = stabgeom.hurwitz([1, 2, 3, 1])
    assert r["stable"] is True and r["lhp"] == 3 and r["rhp"] == 0
    # s^3 + s^2 + s + 1 has roots -1 and +-i: two on the axis.
    r = stabgeom.hurwitz(["1", Fraction(1), 1, 1])
    assert r["stable"] is False and r["axis"] == 2 and r["lhp"] == 1
    assert stabgeom.hurwitz([Fraction(1, 10), 1, 1], gamma="shift:1/20")["stable"] is True
    assert stabgeom.hurwitz([1, 2, 3, 1]) == stabgeom._exact(cli_json("hurwitz", "--", "1", "2", "3", "1"))


def test_region_is_the_commands_answer_with_fractions():
    r = stabgeom.region(plane=("a0", "a1"), coeffs=[None, None, 1])
    assert r.json == stabgeom._exact(cli_json("region", "--plane", "a0,a1", "--coeffs", "_,_,1"))
    assert r.empty is False and r.components == 1 and r.unbounded is True and r.convex is True
    point = r.certificate["components"][0]["point"]
    assert all(isinstance(x, Fraction) for x in point)
    assert all(isinstance(x, Fraction) for x in r.view["k1"])
    assert "<svg" in r._repr_svg_()


def test_a_bounded_region_has_its_boundary_as_arrays():
    # s^2 + a1 s + a0 with its roots in the disc |s + 1| < 1/2: a bounded region of area 1/2.
    r = stabgeom.region(plane=("a0", "a1"), coeffs=[None, None, 1], gamma="disc:-1,1/2")
    assert r.bounded is True and r.area == Fraction(1, 2)
    rings = r.boundary
    assert len(rings) == 1 and rings[0].shape[1] == 2 and rings[0].shape[0] > 100
    # The vertices lie in the exact box the command reports.
    assert rings[0][:, 0].min() >= float(r.bbox["k1"][0]) - 1e-9
    # The same section given as p0 + k1 p1 + k2 p2.
    s = stabgeom.section([0, 0, 1], [1], [0, 1], gamma="disc:-1,1/2")
    assert s.area == r.area


def test_window_frames_the_plot_as_given():
    r = stabgeom.region(plane="a1,a2", coeffs=[1, None, None, 3, 1], window=[0, 6, 0, 8])
    assert r.view == {"k1": [Fraction(0), Fraction(6)], "k2": [Fraction(0), Fraction(8)]}
    with pytest.raises(stabgeom.InputError) as e:
        stabgeom.region(plane="a1,a2", coeffs=[1, None, None, 3, 1], window=[1, 0, 0, 8])
    assert e.value.id == "bad-range"


def test_curve_and_check_and_verify_match_the_command_line():
    c = stabgeom.curve(plane=("a0", "a1"), coeffs=[None, None, 1, 1])
    assert c.json == stabgeom._exact(cli_json("curve", "--plane", "a0,a1", "--coeffs", "_,_,1,1"))
    point = stabgeom.check("nik23.stodola", params={"n": 3, "a[0]": 1, "a[1]": 1, "a[2]": Fraction(1)})
    assert point["violated"] is True
    v = stabgeom.verify(["nik22.n5.mu2"], budget=20)
    assert v["claims"][0]["verdict"] == "confirmed"
    assert v == stabgeom._exact(cli_json("verify", "nik22.n5.mu2", "--seed", "1", "--budget", "20"))


def test_a_claim_text_is_judged_like_its_file():
    with open(os.path.join(EXAMPLES, "n5_mu2.toml"), encoding="utf-8") as f:
        text = f.read()
    from_text = stabgeom.check(text, prove=False)
    from_file = stabgeom.check(os.path.join(EXAMPLES, "n5_mu2.toml"), prove=False)
    assert from_text["claims"][0]["verdict"] == from_file["claims"][0]["verdict"] == "confirmed"


def test_bad_input_raises_a_clear_error():
    with pytest.raises(stabgeom.InputError) as e:
        stabgeom.hurwitz([1, float("nan"), 1])
    assert e.value.id == "bad-usage" and "NaN" in str(e.value)
    with pytest.raises(stabgeom.InputError) as e:
        stabgeom.hurwitz([1, 0.5, 1])
    assert "not an exact number" in str(e.value)
    with pytest.raises(stabgeom.InputError):
        stabgeom.hurwitz([1, object(), 1])
    with pytest.raises(stabgeom.InputError):
        stabgeom.hurwitz("1,2,3")
    with pytest.raises(stabgeom.InputError) as e:
        stabgeom.hurwitz([0, 0, 0])
    assert e.value.id and e.value.exit_code == 2
    # A malformed claim text: the error names the line and the column.
    with pytest.raises(stabgeom.InputError) as e:
        stabgeom.check('id = "x"\nstatement = 3\n')
    assert e.value.id == "bad-claim-file"
    assert e.value.line == 2 and e.value.column == 13
    with pytest.raises(stabgeom.InputError) as e:
        stabgeom.verify(["no.such.claim"])
    assert e.value.id


def test_plot_draws_on_matplotlib_axes():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import stabgeom.plot
    fig, ax = plt.subplots()
    r = stabgeom.region(plane=("a0", "a1"), coeffs=[None, None, 1])
    stabgeom.plot.region(ax, r, grid=12)
    assert ax.get_xlim() == (float(r.view["k1"][0]), float(r.view["k1"][1]))
    assert ax.collections, "nothing was drawn"
    plt.close(fig)


NOTEBOOK = os.path.join(os.path.dirname(__file__), "..", "..", "examples", "python")


def test_the_example_notebook_runs_and_its_twin_script_is_its_cells(tmp_path):
    # The notebook's code cells are the script's, cell for cell; the script runs to its end.
    with open(os.path.join(NOTEBOOK, "explore_plane.ipynb"), encoding="utf-8") as f:
        notebook = json.load(f)
    with open(os.path.join(NOTEBOOK, "explore_plane.py"), encoding="utf-8") as f:
        script = f.read()
    import re
    cells = [c.strip("\n") for c in re.split(r"^# %%", script, flags=re.M) if c.strip() and not c.startswith(" [markdown]")]
    code = ["".join(c["source"]) for c in notebook["cells"] if c["cell_type"] == "code"]
    assert code == cells
    env = dict(os.environ, MPLBACKEND="Agg")
    out = subprocess.run(["python3" if not os.path.exists("/usr/bin/python3") else "/usr/bin/python3",
                          os.path.join(NOTEBOOK, "explore_plane.py")], cwd=tmp_path, env=env, check=True,
                         capture_output=True, text=True).stdout
    assert "<stabgeom.Region 1 component(s), unbounded, convex>" in out
    assert "confirmed" in out.splitlines()[-1]
    assert (tmp_path / "explore_plane.png").stat().st_size > 1000
