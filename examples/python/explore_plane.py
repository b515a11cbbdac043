# %% [markdown]
# # Exploring a plane of coefficients with stabgeom
# The quartic s^4 + 3 s^3 + a2 s^2 + a1 s + 1 in the (a1, a2) plane: its stability region,
# decided exactly, framed around its bend, drawn with Matplotlib; then a claim about it.
# This script is the twin of explore_plane.ipynb (the same cells); the tests run it.

# %%
from fractions import Fraction
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import stabgeom
import stabgeom.plot

# %%
r = stabgeom.region(plane=("a1", "a2"), coeffs=[1, None, None, 3, 1])
print(r)
print("window:", r.view)
print("witness:", r.certificate["components"][0]["point"])

# %%
# The same region, in a window of our choosing (exact rationals).
wide = stabgeom.region(plane=("a1", "a2"), coeffs=[1, None, None, 3, 1], window=[0, 8, 0, 8])
fig, axes = plt.subplots(1, 2, figsize=(9, 4))
stabgeom.plot.region(axes[0], r, grid=24)
stabgeom.plot.region(axes[1], wide, grid=24)
fig.savefig("explore_plane.png")

# %%
# Hurwitz's test at one point, exactly: a2 = 2 at a1 = 3 is on the boundary.
print(stabgeom.hurwitz([1, 3, Fraction(2), 3, 1]))
print(stabgeom.hurwitz([1, 3, Fraction(21, 10), 3, 1])["stable"])

# %%
# A claim file as text: inside the region, a2 > 2 (the bend's height).
claim = """
id = "notebook.bend"
statement = "s^4 + 3 s^3 + a2 s^2 + a1 s + 1 stable implies a2 > 2"
expect = "confirmed"
[parameters]
a1 = ["1/16", 16]
a2 = ["1/16", 16]
[polynomials]
P = "s^4 + 3*s^3 + a2*s^2 + a1*s + 1"
[claim]
hypotheses = "stable(P)"
conclusion = "a2 > 2"
"""
result = stabgeom.check(claim, budget=50)
print(result["claims"][0]["verdict"], result["claims"][0].get("strength"))
