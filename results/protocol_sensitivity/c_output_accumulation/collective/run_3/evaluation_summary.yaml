# post-evaluation of results/experiment_c_powered/collective/run_3/best.txt
config: "runs/replication/protocol_sensitivity/c_output_accumulation/collective/run_3/config.yaml"
trial_steps: 5000
samples: 100
failed: 0
fitness: {mean: 0.49003564202776567, sd: 0.9041118376551976, median: 0.04368049532384655, min: 0.011709965792392805, max: 4.105663027739241}
foraged: {mean: 0.43, sd: 0.8791065253018442, median: 0, min: 0, max: 4}
bootstrap_cluster: {mean: 0.019434395506444005, sd: 0.004705510199288099, median: 0.018875194136677473, min: 0.010975476403889234, max: 0.031292303447245984}
bootstrap_nest: {mean: 0.04060124652132172, sd: 0.04768869214757043, median: 0.020960927941485616, min: 0, max: 0.18993032432608023}
clusters_depleted: {mean: 0.03, sd: 0.1714466079977653, median: 0, min: 0, max: 1}
nest_distance: {mean: 49.70651940917813, sd: 8.81615690514417, median: 52.990675944313246, min: 25.608316335607107, max: 61.696618928480234}
carrying: {mean: 0.11674199999999997, sd: 0.12640044161475086, median: 0.07418, min: 0, max: 0.46824}
