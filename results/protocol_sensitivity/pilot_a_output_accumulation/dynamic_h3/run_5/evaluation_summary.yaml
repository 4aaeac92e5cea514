# post-evaluation of runs/replication/pilot_a_output_accumulation/dynamic_h3/run_5/best.txt
config: "runs/replication/protocol_sensitivity/pilot_a_output_accumulation/dynamic_h3/run_5/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 23.646750297078658, sd: 4.925893110168595, median: 25.008216940930467, min: 7.993751532009756, max: 34.00940984655485}
preys: {mean: 23.64, sd: 4.922674808752583, median: 25, min: 8, max: 34}
bootstrap: {mean: 0.006765787078673511, sd: 0.003772927098836, median: 0.00822063905842432, min: -0.007466693810472133, max: 0.010064369817012092}
collision_penalty: {mean: 1.549e-05, sd: 4.2253801454706254e-05, median: 0, min: 0, max: 0.000252}
collision_steps: {mean: 15.49, sd: 42.253801454706306, median: 0, min: 0, max: 252}
mean_range: {mean: 2.644090504019262, sd: 0.05133675363886287, median: 2.6346640403453128, min: 2.541538975298726, max: 2.809777234148616}
mean_opening_deg: {mean: 89.53738067449387, sd: 0.12315870638771834, median: 89.53992885569308, min: 89.24825573481827, max: 89.8451755202456}
