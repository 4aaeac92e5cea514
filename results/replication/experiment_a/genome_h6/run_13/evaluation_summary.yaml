# post-evaluation of results/experiment_a_powered/genome_h6/run_13/best.txt
config: "runs/replication/replication/experiment_a/genome_h6/run_13/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 21.7965255652179, sd: 5.108742056367418, median: 22.507938167319793, min: 4.991780364187191, max: 32.00923005433809}
preys: {mean: 21.79, sd: 5.105542640754815, median: 22.5, min: 5, max: 32}
bootstrap: {mean: 0.006525565217908393, sd: 0.003666152824831123, median: 0.0077554634912941536, min: -0.00821963581280923, max: 0.009406229050644695}
collision_penalty: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
collision_steps: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
mean_range: {mean: 2.5687233768132454, sd: 4.909590941726864e-15, median: 2.5687233768132502, min: 2.5687233768132502, max: 2.5687233768132502}
mean_opening_deg: {mean: 38.43023966165674, sd: 0, median: 38.43023966165674, min: 38.43023966165674, max: 38.43023966165674}
