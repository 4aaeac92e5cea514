# post-evaluation of runs/replication/pilot_a_output_accumulation/dynamic_h3/run_3/best.txt
config: "runs/replication/protocol_sensitivity/pilot_a_output_accumulation/dynamic_h3/run_3/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 25.43699851860012, sd: 4.3469196080427475, median: 26.008307621286058, min: 6.991917571846658, max: 34.009755232076195}
preys: {mean: 25.43, sd: 4.3444031101911325, median: 26, min: 7, max: 34}
bootstrap: {mean: 0.006998688600104109, sd: 0.002962850706868307, median: 0.007914898162135576, min: -0.008082428153341597, max: 0.009798623754538053}
collision_penalty: {mean: 1.7e-07, sd: 1.1981045636565072e-06, median: 0, min: 0, max: 9e-06}
collision_steps: {mean: 0.17, sd: 1.198104563656504, median: 0, min: 0, max: 9}
mean_range: {mean: 2.85823598476817, sd: 0.012227389252991125, median: 2.8600342461950046, min: 2.8112654705424163, max: 2.8804399012651816}
mean_opening_deg: {mean: 14.880079389288166, sd: 8.315701376248423, median: 12.50355132133552, min: 9.01923021922192, max: 66.58313034748453}
