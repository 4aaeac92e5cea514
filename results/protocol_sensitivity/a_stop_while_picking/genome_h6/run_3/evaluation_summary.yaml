# post-evaluation of results/experiment_a_powered/genome_h6/run_3/best.txt
config: "runs/replication/protocol_sensitivity/a_stop_while_picking/genome_h6/run_3/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 0.008249924127921342, sd: 0.002880109501558448, median: 0.008403718060231437, min: -0.000927634585377064, max: 0.013340224963467049}
preys: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
bootstrap: {mean: 0.008249924127921342, sd: 0.002880109501558448, median: 0.008403718060231437, min: -0.000927634585377064, max: 0.013340224963467049}
collision_penalty: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
collision_steps: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
mean_range: {mean: 2.790543195662187, sd: 3.570611593983174e-15, median: 2.7905431956621833, min: 2.7905431956621833, max: 2.7905431956621833}
mean_opening_deg: {mean: 19.006990412529834, sd: 2.1423669563899043e-14, median: 19.006990412529856, min: 19.006990412529856, max: 19.006990412529856}
