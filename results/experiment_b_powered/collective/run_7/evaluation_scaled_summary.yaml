# post-evaluation of runs/campaigns/experiment_b_powered/collective/run_7/best.txt
config: "configs/predator_prey/scaled.yaml"
trial_steps: 5000
samples: 100
failed: 0
fitness: {mean: 0.2295268295156817, sd: 0.05221668206989084, median: 0.23566053146971572, min: 0.11655375375367721, max: 0.34797968279957664}
preys: {mean: 22.28, sd: 5.210866656625491, median: 23, min: 11, max: 34}
bootstrap: {mean: 0.6726829515681638, sd: 0.07109489984170209, median: 0.6769175274089246, min: 0.43946331981796916, max: 0.8225257830328544}
robots: {mean: 100, sd: 0, median: 100, min: 100, max: 100}
preys_present: {mean: 50, sd: 0, median: 50, min: 50, max: 50}
