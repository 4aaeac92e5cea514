#!/usr/bin/env bash
# The examples of examples/python/ at a tiny scale (docs/python.md): DEAP's CMA-ES on experiment
# A for 3 generations (every fitness finite, the best genome scoring the same again), a PyTorch
# MLP evolved on an experiment-B swarm for 2 generations (scores finite, rewards adding up to
# the fitness; skipped without python3-torch), and the analysis of the committed campaign
# results/experiment_a_powered, whose numbers are checked against values read by hand from its
# runs.csv and setups.csv. Exits 77 (skipped) when the module was not built.
#
#   bash python_examples_test.sh SWARMSENSE_BINARY SOURCE_DIR
set -u

. "$(dirname "${BASH_SOURCE[0]}")/python_lib.sh"
start_test "$@"
EXAMPLES=$SRC/examples/python

require_python_module "$BIN"
on_fail() { show_tails 30 "$TMP"/*.log; }
export PYTHONPATH=$MODULE_DIR PYTHONDONTWRITEBYTECODE=1

# DEAP's CMA-ES: 3 generations of 6 genomes x 1 trial of 100 steps
/usr/bin/python3 "$EXAMPLES/deap_cmaes.py" "$SRC/configs/foraging/dynamic.yaml" --generations 3 \
  --population 6 --samples 1 --steps 100 --threads 2 >"$TMP/deap.log" 2>&1 || fail "deap_cmaes.py exited with $?"
[ "$(grep -c '^generation ' "$TMP/deap.log")" -eq 3 ] || fail "deap_cmaes.py did not print 3 generations"
grep -q "the same when evaluated again" "$TMP/deap.log" || fail "deap_cmaes.py's check is missing"
echo "deap_cmaes.py: $(tail -n 1 "$TMP/deap.log")"

# the PyTorch MLP: 2 generations of 2 antithetic pairs, trials of 60 steps in a 4 m arena with
# 2 m eyes (where predators see preys from the start)
/usr/bin/python3 "$EXAMPLES/torch_policy.py" "$SRC/configs/predator_prey/collective.yaml" --generations 2 \
  --pairs 2 --steps 60 --set arena.size=4 --set sensors.eyes.range=2 >"$TMP/torch.log" 2>&1
code=$?
if [ "$code" -eq 77 ]; then
  echo "torch_policy.py: $(tail -n 1 "$TMP/torch.log")"
else
  [ "$code" -eq 0 ] || fail "torch_policy.py exited with $code"
  [ "$(grep -c '^generation ' "$TMP/torch.log")" -eq 2 ] || fail "torch_policy.py did not print 2 generations"
  grep -q "the same when run again" "$TMP/torch.log" || fail "torch_policy.py's check is missing"
  echo "torch_policy.py: $(tail -n 1 "$TMP/torch.log")"
fi

# the analysis of a committed campaign, against its CSVs read by hand: runs.csv's row for
# dynamic_h3 run 4 (mean 26.32665293640398, the setup's best, as setups.csv says) and
# fixed_h6's best run 12 (mean 24.298006413975454); 21 runs x 100 samples per setup
CAMPAIGN=$SRC/results/experiment_a_powered
/usr/bin/python3 "$EXAMPLES/analysis.py" "$CAMPAIGN" --out "$TMP/summary.npz" >"$TMP/analysis.log" 2>&1 ||
  fail "analysis.py exited with $?"
/usr/bin/python3 - "$TMP/summary.npz" >"$TMP/check.log" 2>&1 <<'PY' || fail "the summary is not the CSVs': $(cat "$TMP/check.log")"
import sys
import numpy as np
s = np.load(sys.argv[1])
assert s["dynamic_h3/fitness"].shape == (21, 100), s["dynamic_h3/fitness"].shape
runs, means = list(s["dynamic_h3/run"]), s["dynamic_h3/run_mean"]
assert abs(means[runs.index(4)] - 26.32665293640398) < 1e-12, means[runs.index(4)]
assert runs[int(np.argmax(means))] == 4
runs, means = list(s["fixed_h6/run"]), s["fixed_h6/run_mean"]
assert runs[int(np.argmax(means))] == 12 and abs(means.max() - 24.298006413975454) < 1e-12, means.max()
assert list(s["genome_h6/term_names"])[:2] == ["preys", "bootstrap"]
PY
grep -q "^dynamic_h3: 21 runs x 100 samples" "$TMP/analysis.log" || fail "analysis.py's table: $(head -n 1 "$TMP/analysis.log")"
echo "analysis.py: $(head -n 1 "$TMP/analysis.log")"
