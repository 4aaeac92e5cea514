# post-evaluation of results/experiment_a_powered/dynamic_h3/run_13/best.txt
config: "runs/replication/replication/experiment_a/dynamic_h3/run_13/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 25.04701736709935, sd: 4.623591547577182, median: 26.006567330302126, min: 9.991381737896363, max: 33.009117134207976}
preys: {mean: 25.04, sd: 4.620813693703651, median: 26, min: 10, max: 33}
bootstrap: {mean: 0.007017367099350456, sd: 0.0033934627699031194, median: 0.008097654215302723, min: -0.008618262103637161, max: 0.009780990639955738}
collision_penalty: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
collision_steps: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
mean_range: {mean: 2.4634506090380612, sd: 0.08605788845739455, median: 2.4524483054674113, min: 2.3267387043864884, max: 2.799963113687383}
mean_opening_deg: {mean: 32.57276097373713, sd: 3.619662421965994, median: 32.03089888847559, min: 26.104689414039843, max: 42.40122821195844}
