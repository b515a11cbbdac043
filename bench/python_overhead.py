"""The Python module's overhead (issue 41), measured in one run, reported as ratios:

- stabgeom.region(...) against the process `stabgeom region --json` at n = 6 and n = 20
  (median of 5 of each);
- 10^4 calls of stabgeom.hurwitz against 10^4 calls of the C++ command itself in this
  process (stabgeom._core.run, the same code without Python's JSON and Fraction work).

    PYTHONPATH=build/python /usr/bin/python3 bench/python_overhead.py build/cli/stabgeom
"""

import statistics
import subprocess
import sys
import time

import stabgeom
from stabgeom import _core

exe = sys.argv[1] if len(sys.argv) > 1 else "stabgeom"


def median_seconds(f, runs=5):
    times = []
    for _ in range(runs):
        t0 = time.perf_counter()
        f()
        times.append(time.perf_counter() - t0)
    return statistics.median(times)


for n in (6, 20):
    coeffs = ["_", "_"] + ["1"] * (n - 1)
    cli = median_seconds(lambda: subprocess.run([exe, "region", "--json", "--plane", "a0,a1", "--coeffs", ",".join(coeffs)],
                                                check=True, capture_output=True))
    py = median_seconds(lambda: stabgeom.region(plane=("a0", "a1"), coeffs=[None, None] + [1] * (n - 1)))
    print("region n = %2d: stabgeom.region %.4f s, stabgeom region --json (process) %.4f s, ratio %.2f" % (n, py, cli, py / cli))

coeffs = [1, 3, 3, 1]
calls = 10000
t0 = time.perf_counter()
for _ in range(calls):
    stabgeom.hurwitz(coeffs)
python_seconds = time.perf_counter() - t0
t0 = time.perf_counter()
for _ in range(calls):
    _core.run(["hurwitz", "--json", "--", "1", "3", "3", "1"])
core_seconds = time.perf_counter() - t0
print("hurwitz x %d: stabgeom.hurwitz %.3f s (%.1f us/call), the C++ command in-process %.3f s (%.1f us/call), ratio %.2f"
      % (calls, python_seconds, 1e6 * python_seconds / calls, core_seconds, 1e6 * core_seconds / calls,
         python_seconds / core_seconds))
