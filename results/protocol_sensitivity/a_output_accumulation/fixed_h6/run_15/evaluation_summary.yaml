# post-evaluation of results/experiment_a_powered/fixed_h6/run_15/best.txt
config: "runs/replication/protocol_sensitivity/a_output_accumulation/fixed_h6/run_15/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 21.757689603380626, sd: 4.889950574274802, median: 22.009354475814426, min: 5.010374612828794, max: 35.009290801985586}
preys: {mean: 21.75, sd: 4.88943408346668, median: 22, min: 5, max: 35}
bootstrap: {mean: 0.007694443380635362, sd: 0.002062745945516678, median: 0.008015932907786114, min: -0.0025438170472909896, max: 0.011261169130505065}
collision_penalty: {mean: 4.839999999999999e-06, sd: 1.8737808157451465e-05, median: 0, min: 0, max: 0.000113}
collision_steps: {mean: 4.84, sd: 18.737808157451468, median: 0, min: 0, max: 113}
mean_range: {mean: 3, sd: 0, median: 3, min: 3, max: 3}
mean_opening_deg: {mean: 90.00000000000479, sd: 5.712978550373078e-14, median: 90.00000000000485, min: 90.00000000000485, max: 90.00000000000485}
