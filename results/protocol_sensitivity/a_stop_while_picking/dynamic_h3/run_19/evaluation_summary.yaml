# post-evaluation of results/experiment_a_powered/dynamic_h3/run_19/best.txt
config: "runs/replication/protocol_sensitivity/a_stop_while_picking/dynamic_h3/run_19/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 0.008097604227768904, sd: 0.003324165143218199, median: 0.00819831895659854, min: -0.0005080831869254322, max: 0.013494735140882726}
preys: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
bootstrap: {mean: 0.008097604227768904, sd: 0.003324165143218199, median: 0.00819831895659854, min: -0.0005080831869254322, max: 0.013494735140882726}
collision_penalty: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
collision_steps: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
mean_range: {mean: 2.2298241986390486, sd: 0.28957714715127625, median: 2.0811704061592637, min: 1.8701789222570053, max: 2.735048767055851}
mean_opening_deg: {mean: 64.93921499451346, sd: 28.326914797966882, median: 81.182419026763, min: 4.998003088861068, max: 89.12356278653208}
