# post-evaluation of runs/replication/pilot_a_stop_while_picking/dynamic_h3/run_4/best.txt
config: "runs/replication/protocol_sensitivity/pilot_a_stop_while_picking/dynamic_h3/run_4/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 1.428222435602696, sd: 1.0067615300646136, median: 1.0088351006126803, min: 0.005816480655279421, max: 4.00872996112259}
preys: {mean: 1.42, sd: 1.0068452580895306, median: 1, min: 0, max: 4}
bootstrap: {mean: 0.0082224356026962, sd: 0.0017002171809333399, median: 0.00823524318919349, min: 0.0033864090943717057, max: 0.013180260104293741}
collision_penalty: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
collision_steps: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
mean_range: {mean: 0.3569579410475791, sd: 0.13437822372523706, median: 0.3186343725972302, min: 0.3172296741774995, max: 0.9741139456245673}
mean_opening_deg: {mean: 89.92896003196353, sd: 0.27048822860745664, median: 89.99507012927114, min: 88.5585175606206, max: 89.99519549232211}
