# post-evaluation of results/experiment_a_powered/genome_h6/run_3/best.txt
config: "runs/replication/protocol_sensitivity/a_output_accumulation/genome_h6/run_3/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 20.724477122479858, sd: 6.793361832275659, median: 21.00569447349337, min: 6.998746100356069, max: 35.00921035037272}
preys: {mean: 20.72, sd: 6.789891476498448, median: 21, min: 7, max: 35}
bootstrap: {mean: 0.004477282479861604, sd: 0.0038537537986676655, median: 0.005563629511072293, min: -0.00846577573671836, max: 0.009515796578523575}
collision_penalty: {mean: 1.6e-07, sd: 1.5999999999999984e-06, median: 0, min: 0, max: 1.6e-05}
collision_steps: {mean: 0.16, sd: 1.5999999999999994, median: 0, min: 0, max: 16}
mean_range: {mean: 2.790543195662187, sd: 3.570611593983174e-15, median: 2.7905431956621833, min: 2.7905431956621833, max: 2.7905431956621833}
mean_opening_deg: {mean: 19.006990412529834, sd: 2.1423669563899043e-14, median: 19.006990412529856, min: 19.006990412529856, max: 19.006990412529856}
