#!/usr/bin/env bash
# Regenerates everything that follows from the built-in claims, so that adding or changing
# a claim is editing one file (proofs/catalogue/*.toml, or *.cpp) and running this:
#  - the committed report, reports/generated/catalogue (verify --all --out);
#  - the verdict tables, from that report: every claim's in docs/verdicts.md, the counts in
#    the README;
#  - tests/regression/certificates.txt: the report's new certificates appended.
# The tests then check the rest against the files (the claims' [[checks]], the table, the
# certificates' replay, the report's reproduction).
#   bash tools/regenerate.sh
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
bash "$root/tools/build.sh" "$root/build"
"$root/build/cli/stabgeom" verify --all --out "$root/reports/generated/catalogue" >/dev/null
"$root/build/tools/stabgeom_regenerate" "$root/reports/generated/catalogue" "$root/README.md" "$root/docs/verdicts.md" \
  "$root/tests/regression/certificates.txt"
