# post-evaluation of runs/replication/pilot_a_output_accumulation/dynamic_h3/run_2/best.txt
config: "runs/replication/protocol_sensitivity/pilot_a_output_accumulation/dynamic_h3/run_2/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 22.43737871564606, sd: 4.2375509264464135, median: 23.008172386772266, min: 13.002176813186265, max: 32.009080359829696}
preys: {mean: 22.43, sd: 4.236100264930641, median: 23, min: 13, max: 32}
bootstrap: {mean: 0.007483165646076988, sd: 0.001877541320541048, median: 0.008124667739590682, min: -0.0002936119332280458, max: 0.010330530024805006}
collision_penalty: {mean: 0.00010445000000000002, sd: 0.0001269843205941885, median: 6.500000000000001e-05, min: 0, max: 0.000816}
collision_steps: {mean: 104.45, sd: 126.9843205941886, median: 65, min: 0, max: 816}
mean_range: {mean: 2.4912335267663943, sd: 0.04046914845856624, median: 2.4891078063000402, min: 2.385137100863402, max: 2.6030912941478626}
mean_opening_deg: {mean: 89.94838702870332, sd: 0.004222730571916541, median: 89.94880326284317, min: 89.93885434263994, max: 89.95773343903791}
