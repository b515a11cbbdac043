#!/usr/bin/env bash
# End-to-end scaling of `region --json` and `curve --json` with the degree: the (a0, a1)
# plane with a2..an of (s + 1)^n, n = 4, 6, ..., 30 (or the degrees given), wall time and
# peak memory of each command, as a Markdown table. A measurement, not a test.
#   bash bench/scaling.sh [BUILD_DIR [n...]]
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${1:-"$root/build"}
shift || true
degrees=("$@")
[[ ${#degrees[@]} -gt 0 ]] || degrees=(4 6 8 10 12 14 16 18 20 22 24 26 28 30)
stabgeom="$build/cli/stabgeom"
[[ -x "$stabgeom" ]] || { echo "scaling.sh: no $stabgeom (bash tools/build.sh first)" >&2; exit 2; }
limit=${STABGEOM_SCALING_LIMIT:-600}  # seconds per command

# c_k = binomial(n, k) for k = 2..n: the coefficients of (s + 1)^n above a1.
coeffs() {
  local n=$1 k c=1 out="_,_"
  for ((k = 1; k <= n; ++k)); do
    c=$((c * (n - k + 1) / k))
    ((k >= 2)) && out+=",$c"
  done
  echo "$out"
}

measure() {  # prints "wall_s peak_MB" or "> limit"
  local t
  t=$(mktemp)
  if /usr/bin/time -f "%e %M" -o "$t" timeout "$limit" "$stabgeom" "$@" --json >/dev/null 2>&1; then
    awk '{ printf "%.2f s | %.0f MB", $1, $2 / 1024 }' "$t"
  else
    echo "> $limit s | -"
  fi
  rm -f "$t"
}

echo "| n | region --json | peak | curve --json | peak |"
echo "|---:|---:|---:|---:|---:|"
for n in "${degrees[@]}"; do
  c=$(coeffs "$n")
  echo "| $n | $(measure region --plane a0,a1 --coeffs "$c") | $(measure curve --plane a0,a1 --coeffs "$c") |"
done
