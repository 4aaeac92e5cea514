# post-evaluation of results/experiment_a_powered/dynamic_h3/run_11/best.txt
config: "runs/replication/protocol_sensitivity/a_output_accumulation/dynamic_h3/run_11/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 20.494975164696335, sd: 5.541748053647526, median: 21.00629037919128, min: 5.995025748675666, max: 31.00891824477204}
preys: {mean: 20.49, sd: 5.538652062250044, median: 21, min: 6, max: 31}
bootstrap: {mean: 0.0049751646963324386, sd: 0.0036792438027529258, median: 0.005696660558057123, min: -0.010426232229568313, max: 0.00900433418042909}
collision_penalty: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
collision_steps: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
mean_range: {mean: 2.98632287057076, sd: 0.003440423439845126, median: 2.986524508449985, min: 2.977187430147293, max: 2.9918815123590297}
mean_opening_deg: {mean: 11.133877468674005, sd: 0.5811304761302185, median: 11.09037697498987, min: 10.244576739291528, max: 12.716881993645185}
