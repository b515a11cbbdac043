#!/usr/bin/env bash
# The proofs report and proof store, reports/generated/proofs: every built-in claim stated in
# the claim language (proofs/catalogue/*.toml) given to the decision procedures, each part
# (each n) with the portfolio (z3 on both encodings, QEPCAD B), each z3 attempt bounded by
# its deterministic resource limit (--prove-effort) and a cap in CPU seconds (--timeout;
# QEPCAD B by wall-clock seconds), the sampling beside each as the exact cross-check. Its
# store.json is what verify reads: every proof, and every part z3 left undecided, keyed by
# the digest of the solver input (proofs/proof_store.hpp). The verdicts where a cap
# decides depend on the machine, so no test reproduces the report; tests check that every
# stored digest matches the claims as they are, and rerun every stored proof with the
# plain z3 and qepcad.
#   RANKS=2 bash tools/prove_catalogue.sh    (under mpirun -n 2, whose output is a plain run's)
#   bash tools/prove_catalogue.sh            (one process)
#   TIMEOUT=20 EFFORT=30000000 bash tools/prove_catalogue.sh
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
bash "$root/tools/build.sh" "$root/build"
mapfile -t ids < <(sed -n 's/^id = "\(.*\)"$/\1/p' "$root"/proofs/catalogue/*.toml | sort)
launch=()
if [[ -n "${RANKS:-}" ]]; then
  launch=(mpirun -n "$RANKS")
  [[ $(id -u) == 0 ]] && launch+=(--allow-run-as-root)
fi
"${launch[@]}" "$root/build/cli/stabgeom" prove "${ids[@]}" --timeout "${TIMEOUT:-10}" --prove-effort "${EFFORT:-15000000}" \
  --budget 200 --out "$root/reports/generated/proofs"
