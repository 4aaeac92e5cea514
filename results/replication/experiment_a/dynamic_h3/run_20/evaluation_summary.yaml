# post-evaluation of results/experiment_a_powered/dynamic_h3/run_20/best.txt
config: "runs/replication/replication/experiment_a/dynamic_h3/run_20/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 21.91633955256526, sd: 3.6282036654634164, median: 22.007616322308202, min: 12.999920061994356, max: 30.009047646065742}
preys: {mean: 21.91, sd: 3.626766375634685, median: 22, min: 13, max: 30}
bootstrap: {mean: 0.00634717256525817, sd: 0.0018763731900622509, median: 0.006889300734204101, min: -6.793800564500179e-05, max: 0.00932066789831332}
collision_penalty: {mean: 7.619999999999999e-06, sd: 1.543692281054051e-05, median: 0, min: 0, max: 9.499999999999999e-05}
collision_steps: {mean: 7.62, sd: 15.436922810540496, median: 0, min: 0, max: 95}
mean_range: {mean: 2.910486140732774, sd: 0.04463290511372899, median: 2.932092959912372, min: 2.7613035680026847, max: 2.956459589409234}
mean_opening_deg: {mean: 12.244999719626746, sd: 1.124019002614335, median: 12.038708758925585, min: 9.885614289141106, max: 15.282734872671522}
