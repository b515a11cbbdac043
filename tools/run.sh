#!/usr/bin/env bash
# The main job: sets everything up, then runs the stabgeom executable with your arguments.
#   bash tools/run.sh hurwitz 6 11 6 1
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
bash "$root/tools/build.sh" "$root/build"
exec "$root/build/cli/stabgeom" "$@"
