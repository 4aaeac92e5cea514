# post-evaluation of results/experiment_a_powered/dynamic_h3/run_11/best.txt
config: "runs/replication/replication/experiment_a/dynamic_h3/run_11/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 20.414688782358784, sd: 5.9779738657234605, median: 21.004703529681073, min: 5.992518849212303, max: 31.007886304629444}
preys: {mean: 20.41, sd: 5.9748547169691815, median: 21, min: 6, max: 31}
bootstrap: {mean: 0.004688782358792129, sd: 0.0036703837227569347, median: 0.005303086408855202, min: -0.0074811507876977055, max: 0.00892713504379974}
collision_penalty: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
collision_steps: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
mean_range: {mean: 2.9645646033633755, sd: 0.009810868931098012, median: 2.965465349367249, min: 2.9394519423088106, max: 2.979286318791672}
mean_opening_deg: {mean: 9.965166226516136, sd: 0.507065264993372, median: 9.947737752157991, min: 9.194078341660182, max: 11.258806050748543}
