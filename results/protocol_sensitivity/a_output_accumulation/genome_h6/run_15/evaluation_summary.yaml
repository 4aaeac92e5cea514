# post-evaluation of results/experiment_a_powered/genome_h6/run_15/best.txt
config: "runs/replication/protocol_sensitivity/a_output_accumulation/genome_h6/run_15/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 23.857136536225198, sd: 4.186128727856713, median: 24.008925221516478, min: 6.9908430108802255, max: 34.00887819890913}
preys: {mean: 23.85, sd: 4.183601947189198, median: 24, min: 7, max: 34}
bootstrap: {mean: 0.007136536225203707, sd: 0.003103653886522634, median: 0.00815840994736552, min: -0.00915698911977435, max: 0.009666954015485462}
collision_penalty: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
collision_steps: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
mean_range: {mean: 2.8128067049401575, sd: 8.926528984957934e-16, median: 2.8128067049401566, min: 2.8128067049401566, max: 2.8128067049401566}
mean_opening_deg: {mean: 18.118380607683257, sd: 4.2847339127798087e-14, median: 18.118380607683214, min: 18.118380607683214, max: 18.118380607683214}
