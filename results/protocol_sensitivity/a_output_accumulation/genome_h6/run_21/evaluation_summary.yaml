# post-evaluation of results/experiment_a_powered/genome_h6/run_21/best.txt
config: "runs/replication/protocol_sensitivity/a_output_accumulation/genome_h6/run_21/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 20.75555296369419, sd: 4.94557995620902, median: 21.007612810412894, min: 7.996607139963012, max: 31.00947304803802}
preys: {mean: 20.75, sd: 4.942855266120806, median: 21, min: 8, max: 31}
bootstrap: {mean: 0.005552963694189935, sd: 0.0035723321269508826, median: 0.006934314151887489, min: -0.00848530795752978, max: 0.009576904559774292}
collision_penalty: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
collision_steps: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
mean_range: {mean: 2.5495657104477303, sd: 6.248570289470554e-15, median: 2.5495657104477365, min: 2.5495657104477365, max: 2.5495657104477365}
mean_opening_deg: {mean: 33.84696516449425, sd: 4.998856231576443e-14, median: 33.8469651644943, min: 33.8469651644943, max: 33.8469651644943}
