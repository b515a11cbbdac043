#!/usr/bin/env bash
# The Debian package (issue 41): cpack -G DEB builds stabgeom_VERSION_amd64.deb, whose
# Depends names packages Debian has, and whose files alone (unpacked, no build tree) run the
# CI recipe of docs/ci.md (tools/user-ci.sh) on a claim file.
#   tests/install/deb_test.sh BUILD_DIR SOURCE_DIR SCRATCH_DIR
set -euo pipefail
build=$1
source=$2
scratch=$3
fail() { echo "deb_test: $*" >&2; exit 1; }
rm -rf "$scratch"
mkdir -p "$scratch/root" "$scratch/work"
(cd "$scratch" && cpack -G DEB --config "$build/CPackConfig.cmake" > cpack.log) || { cat "$scratch/cpack.log"; fail "cpack failed"; }
deb=$(ls "$scratch"/stabgeom_*_amd64.deb 2>/dev/null | head -1)
[[ -n $deb ]] || fail "no stabgeom_VERSION_amd64.deb (cpack wrote: $(ls "$scratch"))"
# Every package of Depends is one Debian knows.
depends=$(dpkg-deb -f "$deb" Depends)
[[ -n $depends ]] || fail "no Depends"
IFS=',' read -ra names <<< "$depends"
for n in "${names[@]}"; do
  n=$(echo "$n" | sed 's/(.*)//; s/ //g')
  apt-cache show "$n" > /dev/null 2>&1 || fail "Depends names $n, which apt does not know"
done
for needed in qepcad z3 librsvg2-bin libz3-4 libgmp10; do
  grep -qw "$needed" <<< "$depends" || fail "Depends lacks $needed: $depends"
done
# Unpacked, the package runs the recipe from its own files.
dpkg-deb -x "$deb" "$scratch/root"
exe="$scratch/root/usr/bin/stabgeom"
cd "$scratch/work"
cp "$scratch/root/usr/share/doc/stabgeom/examples/n5_mu2.toml" lemma.toml
STABGEOM="$exe" bash "$source/tools/user-ci.sh" report lemma.toml > recipe.out || fail "the recipe failed: $(cat recipe.out)"
grep -q "as expected" recipe.out || fail "the recipe's check did not match: $(cat recipe.out)"
[[ -s report/junit.xml ]] || fail "the recipe wrote no report/junit.xml"
# A claim that is not confirmed fails the job.
cp "$scratch/root/usr/share/doc/stabgeom/examples/stodola_cubic.toml" wrong.toml
set +e
STABGEOM="$exe" bash "$source/tools/user-ci.sh" report2 wrong.toml > wrong.out 2>&1
code=$?
set -e
[[ $code == 1 ]] || fail "a refuted claim gave exit $code, not 1: $(cat wrong.out)"
echo "deb_test: $(basename "$deb"), $(du -k "$deb" | cut -f1) KiB; Depends: $depends"
