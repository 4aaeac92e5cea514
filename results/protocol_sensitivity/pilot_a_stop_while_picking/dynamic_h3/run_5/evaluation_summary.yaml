# post-evaluation of runs/replication/pilot_a_stop_while_picking/dynamic_h3/run_5/best.txt
config: "runs/replication/protocol_sensitivity/pilot_a_stop_while_picking/dynamic_h3/run_5/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 3.137602725671257, sd: 1.5419147640635906, median: 3.0075808336311525, min: 0.006434322263762207, max: 8.007002909468808}
preys: {mean: 3.13, sd: 1.5417096636100742, median: 3, min: 0, max: 8}
bootstrap: {mean: 0.007621415671255444, sd: 0.0010214438964526906, median: 0.00769964037400785, min: 0.004631394737675252, max: 0.009855828925012546}
collision_penalty: {mean: 1.869e-05, sd: 3.983138577716439e-05, median: 0, min: 0, max: 0.000188}
collision_steps: {mean: 18.69, sd: 39.83138577716437, median: 0, min: 0, max: 188}
mean_range: {mean: 0.17289791823604958, sd: 0.002675947987046958, median: 0.17355575034621695, min: 0.1670987903731799, max: 0.1768755089398866}
mean_opening_deg: {mean: 48.72378191372786, sd: 0.13581746280459325, median: 48.7484155206162, min: 48.44365644936646, max: 48.929374457133314}
