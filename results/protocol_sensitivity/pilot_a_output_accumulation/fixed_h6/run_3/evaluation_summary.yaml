# post-evaluation of runs/replication/pilot_a_output_accumulation/fixed_h6/run_3/best.txt
config: "runs/replication/protocol_sensitivity/pilot_a_output_accumulation/fixed_h6/run_3/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 22.28799635685608, sd: 4.006554723956771, median: 22.00880962437654, min: 8.996018930134895, max: 35.00980300945497}
preys: {mean: 22.28, sd: 4.005249081145916, median: 22, min: 9, max: 35}
bootstrap: {mean: 0.008000626856070886, sd: 0.0018859830253616537, median: 0.008422186540494793, min: -0.003981069865105168, max: 0.009999825691069684}
collision_penalty: {mean: 4.27e-06, sd: 1.9742716340079622e-05, median: 0, min: 0, max: 0.000188}
collision_steps: {mean: 4.27, sd: 19.7427163400797, median: 0, min: 0, max: 188}
mean_range: {mean: 3, sd: 0, median: 3, min: 3, max: 3}
mean_opening_deg: {mean: 90.00000000000479, sd: 5.712978550373078e-14, median: 90.00000000000485, min: 90.00000000000485, max: 90.00000000000485}
