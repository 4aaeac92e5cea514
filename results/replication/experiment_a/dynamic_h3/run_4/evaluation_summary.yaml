# post-evaluation of results/experiment_a_powered/dynamic_h3/run_4/best.txt
config: "runs/replication/replication/experiment_a/dynamic_h3/run_4/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 26.23671520767215, sd: 4.933957955871015, median: 26.00843093907743, min: 10.99364525504402, max: 39.009721754350295}
preys: {mean: 26.23, sd: 4.9315619260334795, median: 26, min: 11, max: 39}
bootstrap: {mean: 0.006718697672134811, sd: 0.002995502077064151, median: 0.007747071221090708, min: -0.006354744955979768, max: 0.010023205421409423}
collision_penalty: {mean: 3.4899999999999996e-06, sd: 1.171935720649103e-05, median: 0, min: 0, max: 5.9e-05}
collision_steps: {mean: 3.49, sd: 11.719357206491026, median: 0, min: 0, max: 59}
mean_range: {mean: 2.3582680010056474, sd: 0.1534294421899984, median: 2.354389469262954, min: 1.979445602075964, max: 2.807647742115569}
mean_opening_deg: {mean: 73.03416581553287, sd: 1.8164825158521936, median: 73.36610204355529, min: 64.9275217640975, max: 75.89304441111543}
