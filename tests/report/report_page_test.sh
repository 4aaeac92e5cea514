#!/usr/bin/env bash
# The report page of the CI campaign in headless Chromium: it loads, every <img> decoded
# (naturalWidth > 0) and every <video> has its metadata (readyState >= 1), as the page's own
# check writes into #load-status; no script error. A page with a missing figure must fail
# that check. A screenshot is kept in the test folder: report_page_screenshot.png.
#
#   bash report_page_test.sh SWARMSENSE_BINARY SOURCE_DIR
set -u

. "$(dirname "${BASH_SOURCE[0]}")/../lib.sh"
start_test "$@"
CHROMIUM=/usr/bin/chromium
SCREENSHOT=$PWD/report_page_screenshot.png

[ -x "$CHROMIUM" ] || fail "$CHROMIUM is missing (Debian package chromium, scripts/setup.sh)"

# Chromium without a profile, network or background services; $1: extra flags, $2: page
chromium() {
  timeout 60 "$CHROMIUM" --headless --no-sandbox --disable-gpu --disable-quic --no-first-run \
    --disable-background-networking --disable-component-update --disable-sync \
    --user-data-dir="$(mktemp -d -p "$TMP")" --virtual-time-budget=10000 \
    --enable-logging=stderr --v=0 "$@"
}
# the status the page's check wrote, from a DOM dump
page_status() {
  chromium --dump-dom "file://$1" 2>"$TMP/chromium.err" |
    sed -n 's/.*id="load-status" data-status="\([^"]*\)".*/\1/p'
}

# a campaign and its report
CAMPAIGN=$TMP/campaign
"$BIN" campaign "$SRC/configs/campaigns/ci_tiny.yaml" --threads 2 --out "$CAMPAIGN" \
  >"$TMP/campaign.log" 2>&1 || fail "campaign exited with $?: $(tail -n 5 "$TMP/campaign.log")"
"$BIN" report "$CAMPAIGN" >"$TMP/report.log" 2>&1 || fail "report exited with $?: $(cat "$TMP/report.log")"
PAGE=$CAMPAIGN/report/index.html

# 1. everything loads, no script errors
STATUS=$(page_status "$PAGE")
[ "$STATUS" = ok ] || fail "page status '$STATUS' (want ok); chromium: $(grep -i console "$TMP/chromium.err" | head)"
grep -q 'Uncaught' "$TMP/chromium.err" && fail "script error: $(grep Uncaught "$TMP/chromium.err")"
[ "$(grep -c '<img ' "$PAGE")" -ge 4 ] || fail "the page shows fewer than 4 figures"
[ "$(grep -c '<video ' "$PAGE")" -eq 2 ] || fail "the page does not show 2 videos"
# each video links its trial in the viewer, and the linked pages exist
[ "$(grep -o 'class="viewer" href="[^"]*"' "$PAGE" | wc -l)" -eq 2 ] || fail "the page does not link 2 viewer pages"
for link in $(grep -o 'class="viewer" href="[^"]*"' "$PAGE" | sed 's/.*href="\([^"]*\)"/\1/'); do
  [ -s "$(dirname "$PAGE")/$link" ] || fail "the viewer link $link leads nowhere"
done

# 1b. the header states the scale beside the thesis' (ci_tiny: 10 genomes x 3 generations x 2
# samples x 200 steps = 20 s, 2 runs, 5 post-evaluation samples; experiment A: 100 x 1000 x 10
# x 3000 steps = 300 s, 30 runs, 100 samples) and the compute time; task counts are rescaled
# x 3000 / 200 = 15 and say so
REPORT=$CAMPAIGN/report
grep -q "id='scale'" "$PAGE" || fail "the page has no scale header"
SCALE_ROW=$(grep '^dynamic,' "$REPORT/scale.csv") || fail "scale.csv has no row for dynamic"
case "$SCALE_ROW" in
  "dynamic,foraging,A (ch. 3),10,100,3,1000,2,10,200,3000,20,300,2,30,5,100,15.0,"*",config.yaml") ;;
  *) fail "scale.csv says: $SCALE_ROW" ;;
esac
grep -q '| dynamic | foraging | A (ch. 3) | 10 / 100 | 3 / 1000 | 2 / 10 | 200 / 3000 | 20 / 300 | 2 / 30 | 5 / 100 | 15 |' \
  "$REPORT/scale.md" || fail "scale.md lacks the dynamic row: $(cat "$REPORT/scale.md")"
grep -q 'Compute: evolution took .* (the runs.csv seconds column); the runs.* generations.csv seconds columns sum to' \
  "$PAGE" || fail "the page does not state the compute time"
# (headers may break after '_': <wbr> marks where)
sed 's/<wbr>//g' "$PAGE" | grep -q 'task_runs RESCALED x 15 mean ± sd' ||
  fail "the page's rescaled column does not say so"
grep -q 'task_<wbr>runs RESCALED' "$PAGE" || fail "a header cannot break after its underscores"
# each rescaled count is the count x 15 (performance.csv, exact numbers)
/usr/bin/python3 - "$REPORT/performance.csv" <<'PY' || fail "performance.csv: rescaled counts are not 15 x the counts"
import csv, sys
for row in csv.DictReader(open(sys.argv[1])):
    assert float(row["task_factor"]) == 15.0, row
    for level in ("runs", "best"):
        for stat in ("mean", "sd"):
            counted = float(row["task_%s_%s" % (level, stat)])
            rescaled = float(row["task_%s_rescaled_%s" % (level, stat)])
            assert abs(rescaled - 15 * counted) <= 1e-12 * max(1, rescaled), (level, stat, row)
PY
# only the dynamic setup has a thesis gap; the Figure 3.4 caption states the 20 s it plots
grep -q '^fixed,fixed,.*,$' "$REPORT/sensor_range.csv" || fail "sensor_range.csv gives the fixed setup a thesis gap"
grep -q 'over t = 0-20 s (20 s: the whole trial' "$PAGE" || fail "the Figure 3.4 caption does not state its 20 s window"
grep -q 'white-space: nowrap' "$PAGE" || fail "table cells may wrap"
grep -q 'every figure and video loaded\|checking figures and videos' "$PAGE" &&
  fail "the page shows the load check's own text"

# 2. the check catches a missing figure
mv "$CAMPAIGN/report/figures/sensor_range.png" "$TMP/sensor_range.png"
STATUS=$(page_status "$PAGE")
case "$STATUS" in
  "error: image figures/sensor_range.png") ;;
  *) fail "with a figure missing the page status is '$STATUS'" ;;
esac
mv "$TMP/sensor_range.png" "$CAMPAIGN/report/figures/sensor_range.png"

# 3. a screenshot of the whole page, kept as a test artefact
rm -f "$SCREENSHOT"
chromium --hide-scrollbars --window-size=1280,3600 --screenshot="$SCREENSHOT" "file://$PAGE" \
  2>"$TMP/chromium.err" >/dev/null
[ -s "$SCREENSHOT" ] || fail "no screenshot: $(tail -n 3 "$TMP/chromium.err")"
echo "screenshot: $SCREENSHOT"
echo "PASS report_page_test"
