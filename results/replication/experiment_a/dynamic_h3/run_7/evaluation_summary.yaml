# post-evaluation of results/experiment_a_powered/dynamic_h3/run_7/best.txt
config: "runs/replication/replication/experiment_a/dynamic_h3/run_7/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 22.96569207881043, sd: 5.137643530741284, median: 24.007722560855008, min: 7.99059674781269, max: 34.00816781933608}
preys: {mean: 22.96, sd: 5.134395797172264, median: 24, min: 8, max: 34}
bootstrap: {mean: 0.0056920788104387375, sd: 0.003833890206508453, median: 0.007293211330550336, min: -0.009403252187309962, max: 0.008908971700182212}
collision_penalty: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
collision_steps: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
mean_range: {mean: 2.1764385629063874, sd: 0.14125034786204366, median: 2.1298189323755334, min: 1.9760579941334464, max: 2.626238356564369}
mean_opening_deg: {mean: 36.99262362387352, sd: 4.72171103942822, median: 35.10226510588385, min: 31.56682362827626, max: 52.38494375379342}
