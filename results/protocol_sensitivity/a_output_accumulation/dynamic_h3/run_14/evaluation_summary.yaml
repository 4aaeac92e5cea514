# post-evaluation of results/experiment_a_powered/dynamic_h3/run_14/best.txt
config: "runs/replication/protocol_sensitivity/a_output_accumulation/dynamic_h3/run_14/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 26.107198764926878, sd: 4.576382752884529, median: 27.008093068125362, min: 9.990833992826127, max: 34.009588740444016}
preys: {mean: 26.1, sd: 4.5737503122920815, median: 27, min: 10, max: 34}
bootstrap: {mean: 0.00721114492686814, sd: 0.003283736945858407, median: 0.00818143400458543, min: -0.010044641754177352, max: 0.009698692030644126}
collision_penalty: {mean: 1.2380000000000002e-05, sd: 3.99812531827181e-05, median: 0, min: 0, max: 0.000224}
collision_steps: {mean: 12.38, sd: 39.98125318271807, median: 0, min: 0, max: 224}
mean_range: {mean: 1.2698272253638607, sd: 0.2225613029551027, median: 1.1958134821328126, min: 1.0329941971286678, max: 2.288444933187096}
mean_opening_deg: {mean: 89.99954863131306, sd: 0.00043999381618928864, median: 89.99969688310188, min: 89.99732002157363, max: 89.99977786094499}
