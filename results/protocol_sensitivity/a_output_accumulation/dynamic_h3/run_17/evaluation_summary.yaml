# post-evaluation of results/experiment_a_powered/dynamic_h3/run_17/best.txt
config: "runs/replication/protocol_sensitivity/a_output_accumulation/dynamic_h3/run_17/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 14.386989221386388, sd: 6.487231071468818, median: 16.007454624573885, min: 0.005761163583003794, max: 31.00840200450979}
preys: {mean: 14.38, sd: 6.48662960530071, median: 16, min: 0, max: 31}
bootstrap: {mean: 0.006989481386387578, sd: 0.003735201810984103, median: 0.007902169895565591, min: -0.009767170462776005, max: 0.012142252862751219}
collision_penalty: {mean: 2.6e-07, sd: 2.6000000000000018e-06, median: 0, min: 0, max: 2.6e-05}
collision_steps: {mean: 0.26, sd: 2.5999999999999983, median: 0, min: 0, max: 26}
mean_range: {mean: 2.1990284450598265, sd: 0.1136869126742151, median: 2.179711484933388, min: 2.01711074447766, max: 2.5839709742280013}
mean_opening_deg: {mean: 60.08664889853032, sd: 7.555006295861154, median: 58.67617657667449, min: 46.652236949248596, max: 76.94048867017842}
