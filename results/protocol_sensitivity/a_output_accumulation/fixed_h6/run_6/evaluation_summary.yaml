# post-evaluation of results/experiment_a_powered/fixed_h6/run_6/best.txt
config: "runs/replication/protocol_sensitivity/a_output_accumulation/fixed_h6/run_6/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 21.727113631913095, sd: 4.753953445813748, median: 22.008767087777603, min: 4.991109401553874, max: 32.00970847807432}
preys: {mean: 21.72, sd: 4.75050236577909, median: 22, min: 5, max: 32}
bootstrap: {mean: 0.0071160219130997045, sd: 0.004436391524273794, median: 0.008404620460081098, min: -0.018748953065970058, max: 0.009708478074320289}
collision_penalty: {mean: 2.39e-06, sd: 1.37178605099227e-05, median: 0, min: 0, max: 0.000108}
collision_steps: {mean: 2.39, sd: 13.717860509922724, median: 0, min: 0, max: 108}
mean_range: {mean: 3, sd: 0, median: 3, min: 3, max: 3}
mean_opening_deg: {mean: 90.00000000000479, sd: 5.712978550373078e-14, median: 90.00000000000485, min: 90.00000000000485, max: 90.00000000000485}
