# post-evaluation of results/experiment_a_powered/dynamic_h3/run_14/best.txt
config: "runs/replication/protocol_sensitivity/a_stop_while_picking/dynamic_h3/run_14/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 0.0078028979445944665, sd: 0.0034676669076335784, median: 0.008413224514616745, min: -0.0012313388555223322, max: 0.013443971785128196}
preys: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
bootstrap: {mean: 0.0078028979445944665, sd: 0.0034676669076335784, median: 0.008413224514616745, min: -0.0012313388555223322, max: 0.013443971785128196}
collision_penalty: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
collision_steps: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
mean_range: {mean: 1.444246259535582, sd: 0.6884036913912255, median: 1.3237712842364049, min: 0.3422416407636938, max: 2.9395550177999543}
mean_opening_deg: {mean: 89.99890903731074, sd: 0.0010516734407264405, median: 89.99924353945576, min: 89.99257392234806, max: 89.99985507038944}
