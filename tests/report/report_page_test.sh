#!/usr/bin/env bash
# The report page of the CI campaign in headless Chromium: it loads, every <img> decoded
# (naturalWidth > 0) and every <video> has its metadata (readyState >= 1), as the page's own
# check writes into #load-status; no script error. A page with a missing figure must fail
# that check. A screenshot is kept in the test folder: report_page_screenshot.png.
#
#   bash report_page_test.sh SWARMSENSE_BINARY SOURCE_DIR
set -u

BIN=${1:?usage: report_page_test.sh SWARMSENSE_BINARY SOURCE_DIR}
SRC=${2:?usage: report_page_test.sh SWARMSENSE_BINARY SOURCE_DIR}
CHROMIUM=/usr/bin/chromium
SCREENSHOT=$PWD/report_page_screenshot.png

TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
fail() {
  echo "FAIL (report_page_test): $*" >&2
  exit 1
}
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
