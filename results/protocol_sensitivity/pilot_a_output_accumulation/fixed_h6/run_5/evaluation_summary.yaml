# post-evaluation of runs/replication/pilot_a_output_accumulation/fixed_h6/run_5/best.txt
config: "runs/replication/protocol_sensitivity/pilot_a_output_accumulation/fixed_h6/run_5/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 22.547174287126865, sd: 4.29088233673617, median: 23.008109992457406, min: 8.99570162340663, max: 30.009840396555415}
preys: {mean: 22.54, sd: 4.288627196705636, median: 23, min: 9, max: 30}
bootstrap: {mean: 0.00724756712686416, sd: 0.0029392825910238137, median: 0.008112496938223438, min: -0.008448163108368725, max: 0.01002806522166174}
collision_penalty: {mean: 7.328e-05, sd: 0.00016961078915558343, median: 0, min: 0, max: 0.000927}
collision_steps: {mean: 73.28, sd: 169.61078915558335, median: 0, min: 0, max: 927}
mean_range: {mean: 3, sd: 0, median: 3, min: 3, max: 3}
mean_opening_deg: {mean: 90.00000000000479, sd: 5.712978550373078e-14, median: 90.00000000000485, min: 90.00000000000485, max: 90.00000000000485}
