#!/usr/bin/env bash
# The installed stabgeom (issue 41): `cmake --install` into a DESTDIR, then the installed
# binary alone, from a directory outside the checkout, on an installed example; the man
# page and the bash completion against every command's own --help.
#   tests/install/install_test.sh BUILD_DIR SCRATCH_DIR
set -euo pipefail
build=$1
dest=$2
rm -rf "$dest"
mkdir -p "$dest/work"
DESTDIR="$dest" cmake --install "$build" --prefix /usr > "$dest/install.log"
exe="$dest/usr/bin/stabgeom"
share="$dest/usr/share"
fail() { echo "install_test: $*" >&2; exit 1; }

[[ -x $exe ]] || fail "no installed binary"
cd "$dest/work"
# A claim file from the installed examples, judged by the installed binary.
out=$("$exe" check "$share/doc/stabgeom/examples/n5_mu2.toml" --no-prove)
grep -q "confirmed" <<< "$out" || fail "check of an installed example: $out"
# The default proof store is the installed one, beside the binary.
if [[ -f "$share/stabgeom/proofs/store.json" ]]; then
  json=$("$exe" verify nik22.n5.mu2 --budget 20 --json)
  grep -qF "$share/stabgeom/proofs" <<< "$json" || fail "verify does not read the installed proof store"
else
  fail "no proof store installed ($share/stabgeom/proofs/store.json)"
fi
# --version names the version, the git hash and the deciding libraries.
version=$("$exe" --version)
for word in "stabgeom " "(git " "CGAL " "z3 " "qepcad B "; do
  grep -qF "$word" <<< "$version" || fail "--version lacks '$word': $version"
done

# The man page and the completion list every option of every command, and the
# completion no option that a command does not take.
man="$share/man/man1/stabgeom.1"
[[ -s $man ]] || fail "no man page at $man"
completion="$share/bash-completion/completions/stabgeom"
[[ -s $completion ]] || fail "no bash completion at $completion"
commands=$("$exe" --help | awk '/^Subcommands:/ {on = 1; next} on && NF {print $1}')
[[ -n $commands ]] || fail "no subcommands in --help"
for c in $commands; do
  grep -qF ".SS \"stabgeom $c\"" "$man" || fail "the man page has no section for $c"
  options=$("$exe" "$c" --help | grep -oE '^ +(-[a-zA-Z],)?--[a-z][a-z0-9-]*' | sed 's/.*,//; s/ //g' | sort)
  listed=$(sed -n "s/^ *$c) options=\"\(.*\)\" ;;/\1/p" "$completion" | tr ' ' '\n' | sort)
  [[ $options == "$listed" ]] || fail "the completion of $c lists [$(echo $listed)], its --help [$(echo $options)]"
  for o in $options; do
    grep -qF -- "$o" "$man" || fail "the man page lacks $c $o"
  done
done
bash -c "source '$completion'; complete -p stabgeom" > /dev/null || fail "the completion does not load"
# The Python module, where it was built: importable from the installed tree alone.
py="$dest/usr/lib/python3/dist-packages"
if [[ -d $py/stabgeom ]]; then
  out=$(cd "$dest/work" && PYTHONPATH="$py" /usr/bin/python3 -c 'import stabgeom; print(stabgeom.hurwitz([1, 2, 3, 1])["stable"])')
  [[ $out == True ]] || fail "the installed Python module: $out"
  # It finds the installed proof store from its own place, as the binary does.
  out=$(cd "$dest/work" && PYTHONPATH="$py" /usr/bin/python3 -c \
        'import stabgeom; print(stabgeom.verify(["nik22.n5.mu2"], budget=20)["claims"][0]["stored_proof"]["file"])')
  [[ $out == "$share/stabgeom/proofs/"* ]] || fail "the installed Python module does not read the installed store: $out"
fi
echo "install_test: the installed stabgeom works ($(du -sk "$dest/usr" | cut -f1) KiB installed)"
