# post-evaluation of results/experiment_a_powered/genome_h6/run_13/best.txt
config: "runs/replication/protocol_sensitivity/a_output_accumulation/genome_h6/run_13/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 20.536066482007396, sd: 5.087343959055873, median: 22.007645849398564, min: 4.991487937562841, max: 31.009400915453664}
preys: {mean: 20.53, sd: 5.084051116735132, median: 22, min: 5, max: 31}
bootstrap: {mean: 0.006066482007393734, sd: 0.003918406928793377, median: 0.007443414269187692, min: -0.008512062437159445, max: 0.009450586321777678}
collision_penalty: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
collision_steps: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
mean_range: {mean: 2.5687233768132454, sd: 4.909590941726864e-15, median: 2.5687233768132502, min: 2.5687233768132502, max: 2.5687233768132502}
mean_opening_deg: {mean: 38.43023966165674, sd: 0, median: 38.43023966165674, min: 38.43023966165674, max: 38.43023966165674}
