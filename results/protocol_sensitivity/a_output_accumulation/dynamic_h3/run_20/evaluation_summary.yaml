# post-evaluation of results/experiment_a_powered/dynamic_h3/run_20/best.txt
config: "runs/replication/protocol_sensitivity/a_output_accumulation/dynamic_h3/run_20/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 21.28718819879249, sd: 3.6365194061987642, median: 22.007242700561747, min: 9.994511165976844, max: 29.00867010634255}
preys: {mean: 21.28, sd: 3.635070477134849, median: 22, min: 10, max: 29}
bootstrap: {mean: 0.007202468792482626, sd: 0.002177466105620655, median: 0.007890291843808087, min: -0.00548883402315689, max: 0.009330134237960919}
collision_penalty: {mean: 1.427e-05, sd: 3.245069453428656e-05, median: 0, min: 0, max: 0.000174}
collision_steps: {mean: 14.27, sd: 32.45069453428655, median: 0, min: 0, max: 174}
mean_range: {mean: 2.9541538796300064, sd: 0.05379810848003627, median: 2.9782898501520307, min: 2.710396048729091, max: 2.9916647416648345}
mean_opening_deg: {mean: 14.368620661188793, sd: 1.8566138170659345, median: 13.693096065954773, min: 12.019637165326579, max: 22.918315604074333}
