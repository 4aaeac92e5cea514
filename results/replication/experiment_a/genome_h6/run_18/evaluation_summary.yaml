# post-evaluation of results/experiment_a_powered/genome_h6/run_18/best.txt
config: "runs/replication/replication/experiment_a/genome_h6/run_18/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 22.815781053060995, sd: 5.288231336818568, median: 23.00824288212398, min: 9.99450874775284, max: 34.009522311641945}
preys: {mean: 22.81, sd: 5.285189904178688, median: 23, min: 10, max: 34}
bootstrap: {mean: 0.00578862306098948, sd: 0.00350291533137715, median: 0.007214378203689804, min: -0.005474252247159957, max: 0.00954487333386351}
collision_penalty: {mean: 7.5699999999999995e-06, sd: 2.622137881711614e-05, median: 0, min: 0, max: 0.000145}
collision_steps: {mean: 7.57, sd: 26.22137881711614, median: 0, min: 0, max: 145}
mean_range: {mean: 2.2470153947603815, sd: 2.6779586954873804e-15, median: 2.247015394760379, min: 2.247015394760379, max: 2.247015394760379}
mean_opening_deg: {mean: 22.68860594130981, sd: 1.7853057969915867e-14, median: 22.688605941309792, min: 22.688605941309792, max: 22.688605941309792}
