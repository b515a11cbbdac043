#!/usr/bin/env bash
# The proofs report, reports/generated/proofs: every built-in claim stated in the claim language
# (proofs/catalogue/*.toml) given to the decision procedures, each part (each n) with the
# portfolio (z3 on both encodings, QEPCAD B) and the timeout below. Unlike the committed
# report of verify --all, its verdicts depend on the machine where a timeout decides them,
# so no test reproduces it; tests/cli checks that z3 reruns every proof in it.
# The timeout is 60 s, the issue's measure of "decided": every degree that z3 or QEPCAD B
# decides within 60 s is then proved in the report (each undecided part costs 3 x 60 s).
#   RANKS=2 bash tools/prove_catalogue.sh    (under mpirun -n 2, whose output is a plain
#                                             run's: 58 min, 105 min of CPU, 2026-12-22)
#   bash tools/prove_catalogue.sh            (one process: about the CPU time above)
#   TIMEOUT=20 bash tools/prove_catalogue.sh (stabgeom prove's own default)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
bash "$root/tools/build.sh" "$root/build"
mapfile -t ids < <(sed -n 's/^id = "\(.*\)"$/\1/p' "$root"/proofs/catalogue/*.toml | sort)
launch=()
if [[ -n "${RANKS:-}" ]]; then
  launch=(mpirun -n "$RANKS")
  [[ $(id -u) == 0 ]] && launch+=(--allow-run-as-root)
fi
"${launch[@]}" "$root/build/cli/stabgeom" prove "${ids[@]}" --timeout "${TIMEOUT:-60}" --budget 200 --out "$root/reports/generated/proofs"
