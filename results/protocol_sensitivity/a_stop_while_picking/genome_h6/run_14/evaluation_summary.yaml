# post-evaluation of results/experiment_a_powered/genome_h6/run_14/best.txt
config: "runs/replication/protocol_sensitivity/a_stop_while_picking/genome_h6/run_14/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 0.007793227717689371, sd: 0.003464167714870005, median: 0.00837081570143743, min: -0.0012313388555223322, max: 0.013443971785128196}
preys: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
bootstrap: {mean: 0.007793227717689371, sd: 0.003464167714870005, median: 0.00837081570143743, min: -0.0012313388555223322, max: 0.013443971785128196}
collision_penalty: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
collision_steps: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
mean_range: {mean: 2.334715474074962, sd: 4.01693804323107e-15, median: 2.334715474074966, min: 2.334715474074966, max: 2.334715474074966}
mean_opening_deg: {mean: 46.476171649099314, sd: 6.427100869169712e-14, median: 46.47617164909925, min: 46.47617164909925, max: 46.47617164909925}
