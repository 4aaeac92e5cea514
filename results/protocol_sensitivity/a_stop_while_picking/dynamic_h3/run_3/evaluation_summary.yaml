# post-evaluation of results/experiment_a_powered/dynamic_h3/run_3/best.txt
config: "runs/replication/protocol_sensitivity/a_stop_while_picking/dynamic_h3/run_3/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 0.008249924127921342, sd: 0.002880109501558448, median: 0.008403718060231437, min: -0.000927634585377064, max: 0.013340224963467049}
preys: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
bootstrap: {mean: 0.008249924127921342, sd: 0.002880109501558448, median: 0.008403718060231437, min: -0.000927634585377064, max: 0.013340224963467049}
collision_penalty: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
collision_steps: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
mean_range: {mean: 2.422662574774702, sd: 0.4270681963892067, median: 2.589679535716101, min: 0.7634565161684352, max: 2.8830579516326913}
mean_opening_deg: {mean: 89.90672676580527, sd: 0.08539315528663037, median: 89.93738291201458, min: 89.69388583582469, max: 89.99675540727068}
