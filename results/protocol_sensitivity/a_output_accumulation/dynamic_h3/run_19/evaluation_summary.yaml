# post-evaluation of results/experiment_a_powered/dynamic_h3/run_19/best.txt
config: "runs/replication/protocol_sensitivity/a_output_accumulation/dynamic_h3/run_19/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 21.936299827030634, sd: 4.203090431418251, median: 22.008061456971905, min: 7.992711425370297, max: 30.008452160595063}
preys: {mean: 21.93, sd: 4.200180371307303, median: 22, min: 8, max: 30}
bootstrap: {mean: 0.00633917703063438, sd: 0.003549629139794521, median: 0.007530543347077218, min: -0.007288574629702665, max: 0.00957638324711296}
collision_penalty: {mean: 3.9349999999999994e-05, sd: 0.00010822744242071545, median: 0, min: 0, max: 0.000495}
collision_steps: {mean: 39.35, sd: 108.22744242071549, median: 0, min: 0, max: 495}
mean_range: {mean: 2.8044345312653887, sd: 0.01838922238516269, median: 2.8043661354920904, min: 2.7528992458163204, max: 2.848055521181256}
mean_opening_deg: {mean: 31.602645499258664, sd: 7.74284487456662, median: 29.608098227200443, min: 20.420301561906943, max: 62.248846755346484}
