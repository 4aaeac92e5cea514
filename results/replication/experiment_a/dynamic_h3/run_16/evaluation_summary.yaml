# post-evaluation of results/experiment_a_powered/dynamic_h3/run_16/best.txt
config: "runs/replication/replication/experiment_a/dynamic_h3/run_16/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 25.23714731005217, sd: 4.497084145067554, median: 26.00738244784108, min: 7.986130514888196, max: 35.009472392042724}
preys: {mean: 25.23, sd: 4.494339874674691, median: 26, min: 8, max: 35}
bootstrap: {mean: 0.00716010005217171, sd: 0.003596437114148383, median: 0.008166610276724013, min: -0.014107679306990892, max: 0.009713250280639733}
collision_penalty: {mean: 1.279e-05, sd: 3.9281757402723986e-05, median: 0, min: 0, max: 0.00020999999999999998}
collision_steps: {mean: 12.79, sd: 39.28175740272402, median: 0, min: 0, max: 210}
mean_range: {mean: 2.3997968577465523, sd: 0.07361215201222032, median: 2.3910832721501323, min: 2.283404143534633, max: 2.7526869063293065}
mean_opening_deg: {mean: 39.78157297500816, sd: 3.7218918850303324, median: 39.04527768817971, min: 35.49596542031042, max: 55.539064444609856}
