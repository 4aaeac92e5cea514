#!/usr/bin/env bash
# scripts/publish-results.sh on a hand-made campaign folder: it refuses a report whose page
# links a file that would not be published (a left-out best.html) and a file over 2 MB, and
# writes nothing then; with every linked file there it publishes the run's small files and the
# setup's video and viewer page, and leaves the checkpoint behind.
#
#   bash publish_results_test.sh SWARMSENSE_BINARY SOURCE_DIR
set -u

. "$(dirname "${BASH_SOURCE[0]}")/../lib.sh"
start_test "$@"
PUBLISH=$SRC/scripts/publish-results.sh

C=$TMP/campaign
mkdir -p "$C/a/run_1" "$C/report"
echo "seed: 1" >"$TMP/campaign_file.yaml"
printf 'setup,run,seed,run_dir\na,1,1,a/run_1\n' >"$C/runs.csv"
printf 'setup,config\na,configs/foraging/dynamic.yaml\n' >"$C/setups.csv"
for f in config.yaml generations.csv best.txt evaluation.csv checkpoint.txt; do echo x >"$C/a/run_1/$f"; done
echo video >"$C/a/best.mp4"
echo '<video src="../a/best.mp4"></video> <a href="../a/best.html">viewer</a> <a href="#top">top</a>' \
  >"$C/report/index.html"

# 1. the page links a viewer page that is not there
"$PUBLISH" "$TMP/campaign_file.yaml" "$C" "$TMP/out" >"$TMP/one.log" 2>&1 && fail "a dangling link was published"
grep -q "links files that are not published" "$TMP/one.log" && grep -q "^  ../a/best.html$" "$TMP/one.log" ||
  fail "the error does not name ../a/best.html: $(cat "$TMP/one.log")"
[ ! -e "$TMP/out" ] || fail "a refused publication wrote $TMP/out"

# 2. a file over 2 MB
echo viewer >"$C/a/best.html"
head -c 3000000 /dev/zero >"$C/a/best_trace.csv"
"$PUBLISH" "$TMP/campaign_file.yaml" "$C" "$TMP/out" >"$TMP/two.log" 2>&1 && fail "a 3 MB file was published"
grep -q "a/best_trace.csv" "$TMP/two.log" || fail "the error does not name the big file: $(cat "$TMP/two.log")"
[ ! -e "$TMP/out" ] || fail "a refused publication wrote $TMP/out"

# 3. everything linked is there: published, without the checkpoint
rm "$C/a/best_trace.csv"
"$PUBLISH" "$TMP/campaign_file.yaml" "$C" "$TMP/out" >"$TMP/three.log" 2>&1 || fail "publication failed: $(cat "$TMP/three.log")"
for f in campaign_file.yaml runs.csv setups.csv report/index.html a/best.mp4 a/best.html a/run_1/config.yaml \
         a/run_1/generations.csv a/run_1/best.txt a/run_1/evaluation.csv; do
  [ -f "$TMP/out/$f" ] || fail "$f not published"
done
[ ! -e "$TMP/out/a/run_1/checkpoint.txt" ] || fail "the checkpoint was published"
echo "PASS publish_results_test"
