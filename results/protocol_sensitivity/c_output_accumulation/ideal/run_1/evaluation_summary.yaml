# post-evaluation of results/experiment_c_powered/ideal/run_1/best.txt
config: "runs/replication/protocol_sensitivity/c_output_accumulation/ideal/run_1/config.yaml"
trial_steps: 5000
samples: 100
failed: 0
fitness: {mean: 16.663066704278677, sd: 6.1517506754743865, median: 17.136891664876124, min: 4.159740838600195, max: 35.17406087162872}
foraged: {mean: 16.51, sd: 6.142244843473087, median: 17, min: 4, max: 35}
bootstrap_cluster: {mean: 0.02081899192045708, sd: 0.0027047268358305118, median: 0.020786305241304294, min: 0.014118833675313079, max: 0.028209013249682956}
bootstrap_nest: {mean: 0.1322477123582209, sd: 0.0231482441488482, median: 0.12916104223073246, min: 0.07707114606705738, max: 0.18871544662565481}
clusters_depleted: {mean: 1.72, sd: 0.7118052168020876, median: 2, min: 1, max: 4}
nest_distance: {mean: 31.67689525808753, sd: 7.555703989383833, median: 30.382050351002135, min: 16.935729001200766, max: 51.48729898426551}
carrying: {mean: 0.37788920000000004, sd: 0.0732025028230289, median: 0.37222, min: 0.21446, max: 0.58156}
