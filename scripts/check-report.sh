#!/usr/bin/env bash
# Opens a study report in headless Chromium and checks what a reader would see:
# every <img> decoded (the page's inline script sets data-images-ok="yes" on <html> once all
# images have naturalWidth > 0), the tables are present; keeps a full-page screenshot.
# With CHECK_REPORT=drone it checks a drone-requirement report (configs/drone-requirement.toml)
# instead: the section "Drone DAA requirement", its three tables and its figure.
# Usage: scripts/check-report.sh RESULTS_DIR [SCREENSHOT.png]   (default target/ci-artifacts/report.png)
set -euo pipefail
dir=${1:?usage: scripts/check-report.sh RESULTS_DIR [SCREENSHOT.png]}
shot=${2:-target/ci-artifacts/report.png}
html="$(cd "$dir" && pwd)/report.html"
fail() { echo "check-report: $*" >&2; exit 1; }
[ -s "$html" ] || fail "$html is missing or empty (run: seebeseen report $dir)"
chrome=$(command -v chromium || command -v chromium-browser || true)
[ -n "$chrome" ] || fail "chromium is not installed (apt-get install -y chromium)"
mkdir -p "$(dirname "$shot")"
flags=(--headless --no-sandbox --disable-gpu --hide-scrollbars --no-first-run --virtual-time-budget=10000)
dom=$(timeout 180 "$chrome" "${flags[@]}" --dump-dom "file://$html" 2>/dev/null) || fail "chromium --dump-dom failed"
n_img=$(grep -o '<img ' <<<"$dom" | wc -l)
[ "$n_img" -gt 0 ] || fail "no <img> in the rendered page"
loaded=$(grep -o 'data-images="[^"]*"' <<<"$dom" | head -1)
grep -q 'data-images-ok="yes"' <<<"$dom" || fail "not every figure loaded (${loaded:-script did not run})"
if [ "${CHECK_REPORT:-study}" = drone ]; then
  tables="provenance-table encounter-sets configurations-table drone-smallest-range drone-largest-delay drone-requirement-table"
  grep -q 'id="drone-requirement"' <<<"$dom" || fail "section Drone DAA requirement missing"
  grep -q '<img data-figure="drone-rr-vs-sensor-range"' <<<"$dom" || fail "figure drone-rr-vs-sensor-range missing"
else
  tables="provenance-table encounter-sets configurations-table paper-gap-combinations paper-gap-findings"
  grep -q 'id="safety-case"' <<<"$dom" || fail "safety-case section missing"
  grep -q 'id="against-the-paper"' <<<"$dom" || fail "section Against the paper missing"
fi
for t in $tables; do
  grep -q "<table id=\"$t\"" <<<"$dom" || fail "table $t missing"
done
# The findings box opens the page: the first <div> of the body.
first_div=$(grep -o '<div[^>]*>' <<<"$dom" | head -1)
grep -q 'id="findings-box"' <<<"$first_div" || fail "the findings box is not the first box of the page (${first_div:-none})"
timeout 180 "$chrome" "${flags[@]}" --window-size=1600,3000 --screenshot="$shot" "file://$html" >/dev/null 2>&1 \
  || fail "chromium --screenshot failed"
[ -s "$shot" ] || fail "screenshot $shot is empty"
echo "check-report: $html: $n_img figures loaded ($loaded), tables present; screenshot $shot"
