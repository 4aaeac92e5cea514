# post-evaluation of results/experiment_c_powered/collective/run_4/best.txt
config: "runs/replication/replication/experiment_c/collective/run_4/config.yaml"
trial_steps: 5000
samples: 100
failed: 0
fitness: {mean: 6.896743786159063, sd: 5.647608028811842, median: 7.079870210113934, min: 0.017393763024528774, max: 22.16679156239961}
foraged: {mean: 6.82, sd: 5.610920088757657, median: 7, min: 0, max: 22}
bootstrap_cluster: {mean: 0.02292073045385209, sd: 0.0024929335964278144, median: 0.02269466112418854, min: 0.017393763024528774, max: 0.029358597181204517}
bootstrap_nest: {mean: 0.05382305570521076, sd: 0.038441136020821665, median: 0.05922222797805525, min: 0, max: 0.14295816148300666}
clusters_depleted: {mean: 0.57, sd: 0.6396811074214391, median: 0, min: 0, max: 2}
nest_distance: {mean: 33.91187759213901, sd: 4.255974103871589, median: 34.306523411011355, min: 21.252825686659786, max: 41.84752215389065}
carrying: {mean: 0.14098039999999995, sd: 0.09824473004521189, median: 0.15083, min: 0, max: 0.34028}
