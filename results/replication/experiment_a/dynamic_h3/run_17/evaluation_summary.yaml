# post-evaluation of results/experiment_a_powered/dynamic_h3/run_17/best.txt
config: "runs/replication/replication/experiment_a/dynamic_h3/run_17/config.yaml"
trial_steps: 3000
samples: 100
failed: 0
fitness: {mean: 22.44569758490014, sd: 5.436649053393914, median: 24.006885369072105, min: 4.991769756647382, max: 33.00812294213566}
preys: {mean: 22.44, sd: 5.433379810174894, median: 24, min: 5, max: 33}
bootstrap: {mean: 0.0056975849001460735, sd: 0.003974391669382976, median: 0.00728934688387238, min: -0.008230243352618015, max: 0.010305692245874822}
collision_penalty: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
collision_steps: {mean: 0, sd: 0, median: 0, min: 0, max: 0}
mean_range: {mean: 1.8429860460254182, sd: 0.13353435744517264, median: 1.7952771401642695, min: 1.6704179544548778, max: 2.309629901482616}
mean_opening_deg: {mean: 42.325848184943325, sd: 3.7502688144619665, median: 41.660938860894746, min: 36.6816245422545, max: 53.37696776614752}
