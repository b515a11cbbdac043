#!/usr/bin/env bash
# The HTML report in a real browser: renders a report in headless Chromium, takes a
# screenshot, and checks that the plots are in the rendered page and that the page logs
# no errors. A page with a deliberate script error is rendered first, to show that the
# error check sees errors at all. Skipped (exit 77) only when chromium is absent.
#   tests/reports/browser_test.sh path/to/stabgeom
set -euo pipefail
exe=$1
browser=$(command -v chromium || command -v chromium-browser || true)
if [[ -z "$browser" ]]; then
  echo "SKIPPED: chromium is not installed (apt-get install chromium), so the report was not rendered"
  exit 77
fi
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
run_browser() {  # URL, then extra flags; stderr (the console log) to $tmp/log
  timeout 120 "$browser" --headless --no-sandbox --disable-gpu --enable-logging=stderr --v=0 \
    --window-size=1200,3000 "${@:2}" "$1" 2>"$tmp/log"
}
page_errors() {  # console errors and uncaught exceptions in $tmp/log
  grep -E 'CONSOLE|Uncaught' "$tmp/log" | grep -Ei 'error|uncaught' || true
}

# The error check itself: a page that throws must be caught.
printf '<!DOCTYPE html><html><body><script>undefined_function();</script></body></html>\n' >"$tmp/bad.html"
run_browser "file://$tmp/bad.html" --dump-dom >/dev/null
if [[ -z "$(page_errors)" ]]; then
  echo "FAIL: the console log of a page with a script error shows no error; the check below would be blind"
  cat "$tmp/log"
  exit 1
fi

"$exe" verify nik23.stodola nik22.n4.parabola nik23.sec2b.nonconvex nik23.free-coefficient --budget 20 \
  --out "$tmp/report" >/dev/null
url="file://$tmp/report/index.html"
run_browser "$url" --screenshot="$tmp/shot.png" >/dev/null
errors=$(page_errors)
if [[ -n "$errors" ]]; then
  echo "FAIL: the report logs errors:"
  echo "$errors"
  exit 1
fi
size=$(stat -c %s "$tmp/shot.png")
if ((size < 20000)); then
  echo "FAIL: the screenshot is $size bytes: an empty page?"
  exit 1
fi
run_browser "$url" --dump-dom >"$tmp/dom.html"
expected=$(grep -c '"plot": "' "$tmp/report/report.json" || true)
svgs=$(grep -o '<svg ' "$tmp/dom.html" | wc -l)
regions=$(grep -o 'class="region"' "$tmp/dom.html" | wc -l)
curves=$(grep -o 'class="dcurve"' "$tmp/dom.html" | wc -l)
echo "rendered: screenshot $size bytes, $svgs plots ($expected expected), $regions region fills, $curves D-curve paths"
if ((expected < 3 || svgs != expected || regions < expected)); then
  echo "FAIL: the rendered page does not hold the report's plots"
  exit 1
fi
echo "PASS"
