# post-evaluation of results/experiment_a_powered/dynamic_h3/run_13/best.txt
config: "runs/replication/protocol_sensitivity/a_stop_while_picking/dynamic_h3/run_13/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 0.007859573385014161, sd: 0.0034076756748766665, median: 0.008022722845119441, min: -0.0016500140567126298, max: 0.0134525116062698}
preys: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
bootstrap: {mean: 0.007859573385014161, sd: 0.0034076756748766665, median: 0.008022722845119441, min: -0.0016500140567126298, max: 0.0134525116062698}
collision_penalty: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
collision_steps: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
mean_range: {mean: 2.665012980517318, sd: 0.36318326412497204, median: 2.831690618604788, min: 1.626120706695799, max: 2.976692692846897}
mean_opening_deg: {mean: 64.91569797009602, sd: 21.940603152885213, median: 74.12098197576283, min: 9.70656422932945, max: 84.94547206582826}
