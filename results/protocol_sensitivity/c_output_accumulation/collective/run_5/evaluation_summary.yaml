# post-evaluation of results/experiment_c_powered/collective/run_5/best.txt
config: "runs/replication/protocol_sensitivity/c_output_accumulation/collective/run_5/config.yaml"
trial_steps: 5000
samples: 100
failed: 0
fitness: {mean: 2.6283381040910183, sd: 3.6709861969648965, median: 0.04273133174172812, min: 0.013021105301991631, max: 12.120896403156385}
foraged: {mean: 2.58, sd: 3.6436744690440777, median: 0, min: 0, max: 12}
bootstrap_cluster: {mean: 0.02257093715935835, sd: 0.004091526348458174, median: 0.022383938676901777, min: 0.012074945328729733, max: 0.030998989160449596}
bootstrap_nest: {mean: 0.025767166931661128, sd: 0.030994243932481163, median: 0.014087980422262798, min: 0, max: 0.11369046318012421}
clusters_depleted: {mean: 0.19, sd: 0.4425591326123393, median: 0, min: 0, max: 2}
nest_distance: {mean: 37.480573494701005, sd: 6.805135538188234, median: 35.61334789942555, min: 28.529734187249073, max: 65.79963316363987}
carrying: {mean: 0.0943952, sd: 0.11283607200006583, median: 0.0621, min: 0, max: 0.4278}
