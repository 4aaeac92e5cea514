# post-evaluation of results/experiment_a_powered/genome_h6/run_8/best.txt
config: "runs/replication/protocol_sensitivity/a_output_accumulation/genome_h6/run_8/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 18.88456997564593, sd: 7.315925586022607, median: 21.00570313915093, min: 3.993851554231772, max: 31.008699662998257}
preys: {mean: 18.88, sd: 7.311648379141466, median: 21, min: 4, max: 31}
bootstrap: {mean: 0.004587965645937677, sd: 0.004698013584402243, median: 0.006819845858786918, min: -0.006148445768228231, max: 0.009627433475414168}
collision_penalty: {mean: 1.799e-05, sd: 5.397277559150079e-05, median: 0, min: 0, max: 0.000261}
collision_steps: {mean: 17.99, sd: 53.972775591500806, median: 0, min: 0, max: 261}
mean_range: {mean: 2.046201982190723, sd: 3.124285144735277e-15, median: 2.04620198219072, min: 2.04620198219072, max: 2.04620198219072}
mean_opening_deg: {mean: 60.21271971211692, sd: 5.712978550373078e-14, median: 60.212719712116865, min: 60.212719712116865, max: 60.212719712116865}
