#!/usr/bin/env bash
# The CI job of docs/ci.md, for a repository of claim files: the installed stabgeom judges
# each file, expecting `confirmed`, and writes a report (index.html, junit.xml) to publish.
# Our own tests run this very script on the installed package (tests/install/deb_test.sh),
# so the recipe cannot rot.
#   tools/user-ci.sh REPORT_DIR FILE.toml...      (STABGEOM=path/to/stabgeom to choose one)
# Exit: 0 every claim confirmed; 1 one was not; 3 one was inconclusive; 2 bad input.
set -euo pipefail
[[ $# -ge 2 ]] || { echo "usage: tools/user-ci.sh REPORT_DIR FILE.toml..." >&2; exit 2; }
stabgeom=${STABGEOM:-stabgeom}
report=$1
shift
"$stabgeom" --version
# The report first (it is published whatever the verdicts), then the verdicts as the exit code.
claims=()
for f in "$@"; do claims+=(--claims "$f"); done
"$stabgeom" verify "${claims[@]}" --out "$report" > /dev/null
"$stabgeom" check "$@" --expect confirmed
