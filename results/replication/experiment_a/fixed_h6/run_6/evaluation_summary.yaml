# post-evaluation of results/experiment_a_powered/fixed_h6/run_6/best.txt
config: "runs/replication/replication/experiment_a/fixed_h6/run_6/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 21.536946335966284, sd: 4.70158743311573, median: 22.008706039222073, min: 4.985429700752199, max: 31.009816076123684}
preys: {mean: 21.53, sd: 4.697850357322802, median: 22, min: 5, max: 31}
bootstrap: {mean: 0.006950945966284131, sd: 0.004770979868735967, median: 0.00849430097063285, min: -0.01868990900601677, max: 0.009816076123683948}
collision_penalty: {mean: 4.609999999999999e-06, sd: 2.2025648501671678e-05, median: 0, min: 0, max: 0.00013199999999999998}
collision_steps: {mean: 4.61, sd: 22.02564850167166, median: 0, min: 0, max: 132}
mean_range: {mean: 3, sd: 0, median: 3, min: 3, max: 3}
mean_opening_deg: {mean: 90.00000000000479, sd: 5.712978550373078e-14, median: 90.00000000000485, min: 90.00000000000485, max: 90.00000000000485}
