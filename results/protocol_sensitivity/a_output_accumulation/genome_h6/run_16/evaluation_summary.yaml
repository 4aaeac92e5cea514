# post-evaluation of results/experiment_a_powered/genome_h6/run_16/best.txt
config: "runs/replication/protocol_sensitivity/a_output_accumulation/genome_h6/run_16/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 19.986711590854036, sd: 3.9540063534745697, median: 20.0082016894533, min: 7.991471389316595, max: 27.00893666880505}
preys: {mean: 19.98, sd: 3.951677817808225, median: 20, min: 8, max: 27}
bootstrap: {mean: 0.006742890854028384, sd: 0.0032234058962036767, median: 0.0077836725774709445, min: -0.008528610683404832, max: 0.009645204951109734}
collision_penalty: {mean: 3.130000000000001e-05, sd: 6.792070540138859e-05, median: 0, min: 0, max: 0.000421}
collision_steps: {mean: 31.3, sd: 67.92070540138863, median: 0, min: 0, max: 421}
mean_range: {mean: 2.160165137358567, sd: 5.355917390974761e-15, median: 2.1601651373585615, min: 2.1601651373585615, max: 2.1601651373585615}
mean_opening_deg: {mean: 67.35932715651485, sd: 5.712978550373078e-14, median: 67.3593271565148, min: 67.3593271565148, max: 67.3593271565148}
