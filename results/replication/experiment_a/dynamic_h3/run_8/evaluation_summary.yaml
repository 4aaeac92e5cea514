# post-evaluation of results/experiment_a_powered/dynamic_h3/run_8/best.txt
config: "runs/replication/replication/experiment_a/dynamic_h3/run_8/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 18.65552518607159, sd: 4.510222190730481, median: 19.007639398009704, min: 6.995668328221722, max: 28.007601832819972}
preys: {mean: 18.65, sd: 4.506728975721312, median: 19, min: 7, max: 28}
bootstrap: {mean: 0.005716616071588032, sd: 0.004341051921188505, median: 0.007542961587464354, min: -0.014397736686753326, max: 0.009784514705942162}
collision_penalty: {mean: 0.00019143, sd: 0.0002880889402159471, median: 1.1e-05, min: 0, max: 0.001157}
collision_steps: {mean: 191.43, sd: 288.08894021594705, median: 11, min: 0, max: 1157}
mean_range: {mean: 2.9997130035665664, sd: 0.000577168484107756, median: 2.999996745898089, min: 2.9969304292930987, max: 2.9999975581976837}
mean_opening_deg: {mean: 89.56143402423997, sd: 0.11621776361687434, median: 89.54721224324413, min: 89.34015337727242, max: 89.82098581796242}
