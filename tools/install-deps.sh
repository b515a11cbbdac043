#!/usr/bin/env bash
# Installs exactly the Debian packages stabgeom needs to build and test (rsvg-convert renders
# region --png; qepcad is run by
# `stabgeom prove`; z3 reruns a report's claims/*.smt2; Open MPI lets `mpirun` share out
# verify, prove and check; help2man writes the man page stabgeom(1); pybind11 builds the Python module,
# whose tests use NumPy, Matplotlib and pytest), plus any given as
# arguments (tools/test.sh adds chromium for the browser test).
# Idempotent: prints nothing and touches nothing when every package is present.
#   tools/install-deps.sh [extra packages...]
set -euo pipefail

packages=(
  cmake g++ make ccache pkg-config
  libcgal-dev libgmp-dev libmpfr-dev libmpfi-dev libboost-dev
  libeigen3-dev libnlopt-cxx-dev
  catch2 libbenchmark-dev
  libcli11-dev nlohmann-json3-dev libfmt-dev
  libtomlplusplus-dev libginac-dev libz3-dev libssl-dev
  qepcad z3
  libopenmpi-dev openmpi-bin
  librsvg2-bin
  help2man
  pybind11-dev python3-dev python3-numpy python3-matplotlib python3-pytest
  "$@"
)

missing=()
for p in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null || true)
  [[ "$status" == "install ok installed" ]] || missing+=("$p")
done
[[ ${#missing[@]} -eq 0 ]] && exit 0

echo "stabgeom: installing missing Debian packages: ${missing[*]}" >&2
if [[ $(id -u) -ne 0 ]]; then
  echo "stabgeom: not root; run as root or install them yourself: apt-get install ${missing[*]}" >&2
  exit 1
fi
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
