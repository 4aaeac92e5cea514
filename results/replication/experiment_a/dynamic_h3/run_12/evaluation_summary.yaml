# post-evaluation of results/experiment_a_powered/dynamic_h3/run_12/best.txt
config: "runs/replication/replication/experiment_a/dynamic_h3/run_12/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 24.517611709467403, sd: 3.845570584948583, median: 25.006981532808574, min: 15.001230333313158, max: 36.00940662371962}
preys: {mean: 24.51, sd: 3.8441743935046415, median: 25, min: 15, max: 36}
bootstrap: {mean: 0.007633669467418267, sd: 0.0018701542383102129, median: 0.00818455906004734, min: 0.0009224417851499859, max: 0.009785804094199563}
collision_penalty: {mean: 2.196e-05, sd: 7.607650588371386e-05, median: 0, min: 0, max: 0.000464}
collision_steps: {mean: 21.96, sd: 76.07650588371385, median: 0, min: 0, max: 464}
mean_range: {mean: 2.0290028407885154, sd: 0.09565385226115208, median: 2.0318055177468812, min: 1.8014530867641063, max: 2.285450613475977}
mean_opening_deg: {mean: 68.168629934701, sd: 1.1898834229882362, median: 68.09901017779275, min: 65.11801606994781, max: 71.34848212312811}
