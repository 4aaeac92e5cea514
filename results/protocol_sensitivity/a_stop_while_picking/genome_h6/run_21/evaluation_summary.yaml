# post-evaluation of results/experiment_a_powered/genome_h6/run_21/best.txt
config: "runs/replication/protocol_sensitivity/a_stop_while_picking/genome_h6/run_21/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 0.007800773104939795, sd: 0.003117525757564297, median: 0.008168553219024644, min: 0.00047283631826945, max: 0.013312507415809222}
preys: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
bootstrap: {mean: 0.007800773104939795, sd: 0.003117525757564297, median: 0.008168553219024644, min: 0.00047283631826945, max: 0.013312507415809222}
collision_penalty: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
collision_steps: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
mean_range: {mean: 2.5495657104477303, sd: 6.248570289470554e-15, median: 2.5495657104477365, min: 2.5495657104477365, max: 2.5495657104477365}
mean_opening_deg: {mean: 33.84696516449425, sd: 4.998856231576443e-14, median: 33.8469651644943, min: 33.8469651644943, max: 33.8469651644943}
