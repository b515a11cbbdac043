#!/usr/bin/env bash
# Regenerates the built-in catalogue's report with the default seed and budget and compares
# it with the committed one (reports/generated/catalogue): every verdict, certificate and line of
# content must be equal. Only the run record (run.json), the JUnit file (times) and the
# HTML lines marked data-volatile (times, build) are left out of the comparison.
#   tools/check-report.sh path/to/stabgeom [committed-dir]
# Regenerate the committed report with: bash tools/run.sh verify --all --out reports/generated/catalogue
set -euo pipefail
exe=$1
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
committed=${2:-$root/reports/generated/catalogue}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$exe" verify --all --out "$tmp/report" >/dev/null
stable() { grep -v 'data-volatile' "$1"; }
status=0
# Every file of either report, once.
files=$({ (cd "$committed" && find . -type f ! -name run.json ! -name junit.xml)
          (cd "$tmp/report" && find . -type f ! -name run.json ! -name junit.xml); } | sort -u)
for f in $files; do
  if [[ ! -f "$committed/$f" || ! -f "$tmp/report/$f" ]]; then
    echo "only in one of the reports: $f"
    status=1
  elif ! diff -q <(stable "$committed/$f") <(stable "$tmp/report/$f") >/dev/null; then
    echo "differs: $f"
    diff <(stable "$committed/$f") <(stable "$tmp/report/$f") | head -20
    status=1
  fi
done
if ((status == 0)); then
  echo "the committed report is reproduced exactly ($(cd "$committed" && find . -type f | wc -l) files)"
else
  echo "FAIL: the committed report differs from a fresh run; regenerate it with"
  echo "  bash tools/run.sh verify --all --out reports/generated/catalogue"
fi
exit $status
