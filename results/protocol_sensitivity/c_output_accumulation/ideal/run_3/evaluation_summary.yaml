# post-evaluation of results/experiment_c_powered/ideal/run_3/best.txt
config: "runs/replication/protocol_sensitivity/c_output_accumulation/ideal/run_3/config.yaml"
trial_steps: 5000
samples: 100
failed: 0
fitness: {mean: 22.763463531042234, sd: 6.763009862890937, median: 22.169759045238646, min: 7.130703125337542, max: 43.20792638885544}
foraged: {mean: 22.58, sd: 6.752747289777394, median: 22, min: 7, max: 43}
bootstrap_cluster: {mean: 0.020225557269880477, sd: 0.0024622813265931147, median: 0.02054748693637134, min: 0.011664803340332658, max: 0.025278552768268382}
bootstrap_nest: {mean: 0.16323797377235544, sd: 0.02210620510704758, median: 0.16349642285072574, min: 0.11093616614574954, max: 0.22376698919333293}
clusters_depleted: {mean: 2.5, sd: 0.8819171036881969, median: 2, min: 1, max: 5}
nest_distance: {mean: 27.71385606102586, sd: 5.4874127261038375, median: 27.84814187897088, min: 17.393857855028106, max: 50.66110891042043}
carrying: {mean: 0.44901240000000003, sd: 0.060156718007671806, median: 0.44261, min: 0.328, max: 0.64178}
