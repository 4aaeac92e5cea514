# post-evaluation of runs/replication/pilot_a_output_accumulation/genome_h6/run_4/best.txt
config: "runs/replication/protocol_sensitivity/pilot_a_output_accumulation/genome_h6/run_4/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 23.29661663129562, sd: 4.7644335223588135, median: 24.007555836991244, min: 7.991460826123928, max: 33.0089902273003}
preys: {mean: 23.29, sd: 4.761578127325673, median: 24, min: 8, max: 33}
bootstrap: {mean: 0.006618991295611424, sd: 0.003608740367624843, median: 0.008103787396930393, min: -0.009239099938506301, max: 0.009757320483362152}
collision_penalty: {mean: 2.36e-06, sd: 1.1587628373102562e-05, median: 0, min: 0, max: 8.099999999999999e-05}
collision_steps: {mean: 2.36, sd: 11.58762837310257, median: 0, min: 0, max: 81}
mean_range: {mean: 3, sd: 0, median: 3, min: 3, max: 3}
mean_opening_deg: {mean: 36.62729672136938, sd: 3.5706115939831735e-14, median: 36.62729672136935, min: 36.62729672136935, max: 36.62729672136935}
