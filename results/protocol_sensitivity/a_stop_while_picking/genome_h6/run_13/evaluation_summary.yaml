# post-evaluation of results/experiment_a_powered/genome_h6/run_13/best.txt
config: "runs/replication/protocol_sensitivity/a_stop_while_picking/genome_h6/run_13/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 0.007859573385014161, sd: 0.0034076756748766665, median: 0.008022722845119441, min: -0.0016500140567126298, max: 0.0134525116062698}
preys: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
bootstrap: {mean: 0.007859573385014161, sd: 0.0034076756748766665, median: 0.008022722845119441, min: -0.0016500140567126298, max: 0.0134525116062698}
collision_penalty: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
collision_steps: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
mean_range: {mean: 2.5687233768132454, sd: 4.909590941726864e-15, median: 2.5687233768132502, min: 2.5687233768132502, max: 2.5687233768132502}
mean_opening_deg: {mean: 38.43023966165674, sd: 0, median: 38.43023966165674, min: 38.43023966165674, max: 38.43023966165674}
