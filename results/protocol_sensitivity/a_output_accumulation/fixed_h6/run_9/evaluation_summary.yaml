# post-evaluation of results/experiment_a_powered/fixed_h6/run_9/best.txt
config: "runs/replication/protocol_sensitivity/a_output_accumulation/fixed_h6/run_9/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 23.307191175681186, sd: 4.641940780313293, median: 24.0073905386539, min: 3.9948631274939785, max: 32.00945448541645}
preys: {mean: 23.3, sd: 4.639531498465392, median: 24, min: 4, max: 32}
bootstrap: {mean: 0.007223275681177857, sd: 0.0029646292822631862, median: 0.008211115328527026, min: -0.008044657591971233, max: 0.009489647061742495}
collision_penalty: {mean: 3.2099999999999994e-05, sd: 8.603176533388488e-05, median: 0, min: 0, max: 0.0004919999999999999}
collision_steps: {mean: 32.1, sd: 86.03176533388489, median: 0, min: 0, max: 492}
mean_range: {mean: 3, sd: 0, median: 3, min: 3, max: 3}
mean_opening_deg: {mean: 90.00000000000479, sd: 5.712978550373078e-14, median: 90.00000000000485, min: 90.00000000000485, max: 90.00000000000485}
