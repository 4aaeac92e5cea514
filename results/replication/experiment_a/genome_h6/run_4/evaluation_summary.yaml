# post-evaluation of results/experiment_a_powered/genome_h6/run_4/best.txt
config: "runs/replication/replication/experiment_a/genome_h6/run_4/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 20.906434927523232, sd: 3.784980884568849, median: 20.50635858285944, min: 13.00384231729284, max: 31.008056496628672}
preys: {mean: 20.9, sd: 3.783269923377304, median: 20.5, min: 13, max: 31}
bootstrap: {mean: 0.006531687523223581, sd: 0.002223627505790973, median: 0.007074820499874963, min: -0.0016642100815961235, max: 0.010119083822349748}
collision_penalty: {mean: 9.676000000000004e-05, sd: 9.635468149739609e-05, median: 8.199999999999999e-05, min: 0, max: 0.000384}
collision_steps: {mean: 96.76, sd: 96.35468149739611, median: 82, min: 0, max: 384}
mean_range: {mean: 1.8295846677347714, sd: 6.694896738718451e-16, median: 1.829584667734772, min: 1.829584667734772, max: 1.829584667734772}
mean_opening_deg: {mean: 81.05404528186754, sd: 1.1425957100746156e-13, median: 81.05404528186743, min: 81.05404528186743, max: 81.05404528186743}
