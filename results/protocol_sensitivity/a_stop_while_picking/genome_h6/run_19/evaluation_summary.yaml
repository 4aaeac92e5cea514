# post-evaluation of results/experiment_a_powered/genome_h6/run_19/best.txt
config: "runs/replication/protocol_sensitivity/a_stop_while_picking/genome_h6/run_19/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 0.008097539468521904, sd: 0.003324182165549019, median: 0.00819831895659854, min: -0.0005080831869254322, max: 0.013494735140882726}
preys: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
bootstrap: {mean: 0.008097539468521904, sd: 0.003324182165549019, median: 0.00819831895659854, min: -0.0005080831869254322, max: 0.013494735140882726}
collision_penalty: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
collision_steps: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
mean_range: {mean: 2.174084789497122, sd: 4.01693804323107e-15, median: 2.174084789497118, min: 2.174084789497118, max: 2.174084789497118}
mean_opening_deg: {mean: 39.499606874010055, sd: 9.997712463152887e-14, median: 39.499606874009956, min: 39.499606874009956, max: 39.499606874009956}
