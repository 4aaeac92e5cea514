# post-evaluation of results/experiment_a_powered/dynamic_h3/run_2/best.txt
config: "runs/replication/replication/experiment_a/dynamic_h3/run_2/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 23.74737250654599, sd: 4.221262362126374, median: 23.008005612374703, min: 14.00411587369042, max: 38.009497402429126}
preys: {mean: 23.74, sd: 4.2202494061968725, median: 23, min: 14, max: 38}
bootstrap: {mean: 0.007372506546000541, sd: 0.0013531382714928569, median: 0.007591201612218239, min: 0.0034775628288686313, max: 0.009866620413118584}
collision_penalty: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
collision_steps: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
mean_range: {mean: 1.9636293711739592, sd: 0.04318169830368372, median: 1.964656086657652, min: 1.8760122231247784, max: 2.0700136078036238}
mean_opening_deg: {mean: 89.99165710251985, sd: 0.00042814669466718105, median: 89.99169120329304, min: 89.99075332732153, max: 89.99270838221885}
