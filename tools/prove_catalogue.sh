#!/usr/bin/env bash
# The proofs report, reports/proofs: every built-in claim stated in the claim language
# (proofs/catalogue/*.toml) given to the decision procedures, each part (each n) with the
# portfolio (z3 on both encodings, QEPCAD B) and the timeout below. Unlike the committed
# report of verify --all, its verdicts depend on the machine where a timeout decides them,
# so no test reproduces it; tests/cli checks that z3 reruns every proof in it.
#   bash tools/prove_catalogue.sh            (about 15 minutes at the default timeout)
#   TIMEOUT=60 bash tools/prove_catalogue.sh
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
bash "$root/tools/build.sh" "$root/build"
mapfile -t ids < <(sed -n 's/^id = "\(.*\)"$/\1/p' "$root"/proofs/catalogue/*.toml | sort)
"$root/build/cli/stabgeom" prove "${ids[@]}" --timeout "${TIMEOUT:-20}" --budget 200 --out "$root/reports/proofs"
