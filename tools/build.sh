#!/usr/bin/env bash
# Installs missing packages, configures and builds one build tree.
#   tools/build.sh [BUILD_DIR [extra cmake arguments...]]
# Quiet on success (the log is BUILD_DIR/build.log); prints the log on failure.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${1:-"$root/build"}
shift || true

bash "$root/tools/install-deps.sh"
mkdir -p "$build"
log="$build/build.log"
jobs=$(nproc 2>/dev/null || echo 2)
if ! { cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release "$@" &&
       cmake --build "$build" -j"$jobs"; } >"$log" 2>&1; then
  cat "$log" >&2
  echo "stabgeom: the build failed; the log above is in $log" >&2
  exit 1
fi
