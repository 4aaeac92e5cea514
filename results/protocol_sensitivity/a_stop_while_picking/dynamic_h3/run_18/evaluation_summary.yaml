# post-evaluation of results/experiment_a_powered/dynamic_h3/run_18/best.txt
config: "runs/replication/protocol_sensitivity/a_stop_while_picking/dynamic_h3/run_18/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 0.008503212151431443, sd: 0.003176985416565569, median: 0.00897405368990202, min: -0.0004703404130905514, max: 0.013414505168242165}
preys: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
bootstrap: {mean: 0.008503212151431443, sd: 0.003176985416565569, median: 0.00897405368990202, min: -0.0004703404130905514, max: 0.013414505168242165}
collision_penalty: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
collision_steps: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
mean_range: {mean: 1.702892800926523, sd: 0.3118449242684907, median: 1.669124992590783, min: 1.052290597425851, max: 2.6884442834536593}
mean_opening_deg: {mean: 65.92839849055869, sd: 21.269272150733425, median: 78.41243226559178, min: 18.933114166844412, max: 83.10947128913413}
