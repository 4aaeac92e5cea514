"""The report's scale header (scale.csv) and its task counts rescaled to the thesis' trial
length, on a hand-made campaign whose numbers are checked by hand. Run with report/ on
PYTHONPATH (report_stats_test.sh runs every *_test.py here)."""

import contextlib
import csv
import io
import math
import os
import shutil
import tempfile
import unittest

import swarmsense_report

CONFIG = """scenario: foraging
seed: %d
threads: 0
evolution:
  population: 40
  elites: 5
  generations: 2
  samples: 3
controller:
  hidden: 3
trial:
  steps: 1500
  control_dt: 0.1
jbot_compat:
  output_accumulation: false
"""

CAMPAIGN = """seed: 1
runs: 2
samples: 2
overrides:
  evolution.population: 40
  evolution.generations: 2
  evolution.samples: 3
  trial.steps: 1500
setups:
  dyn:
    config: configs/foraging/dynamic.yaml
    overrides:
      controller.hidden: 3
"""

RUNS_HEADER = ("setup,run,seed,scenario,variant,hidden,genes,generations,best_generation,"
               "best_fitness,samples,failed,mean,sd,median,min,max,run_dir,seconds")


def write(path, text):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write(text)


def make_campaign(root, configs=True):
    """Setup dyn (experiment A's dynamic sensors, 3 hidden neurons), 2 runs of 150 s trials
    (1,500 steps: the thesis' 3,000 are twice that). Run 1's samples consumed 1 and 3 preys
    (mean 2), run 2's 4 and 4 (mean 4, the best run); evolution took 10.5 s and 20.25 s
    (runs.csv), whose generations.csv seconds are 5 + 5.5 and 10 + 10.25."""
    write(os.path.join(root, "campaign.yaml"), CAMPAIGN)
    write(os.path.join(root, "log.txt"), "2026-01-01 00:00:00  campaign c.yaml: swarmsense "
          "campaign c.yaml --threads 2 --out x\n")
    write(os.path.join(root, "setups.csv"),
          "setup,config,scenario,variant,hidden,genes,runs,best_run,best_mean,trace,video\n"
          "dyn,configs/foraging/dynamic.yaml,foraging,dynamic,3,59,2,2,4.001,,\n")
    runs = [RUNS_HEADER]
    for k, (preys, seconds, per_generation) in enumerate(
            [((1, 3), 10.5, (5, 5.5)), ((4, 4), 20.25, (10, 10.25))], 1):
        mean = sum(preys) / 2 + 0.001
        runs.append("dyn,%d,%d,foraging,dynamic,3,59,2,1,%r,2,0,%r,1,%r,%r,%r,dyn/run_%d,%r" %
                    (k, k, mean, mean, mean, min(preys), max(preys), k, seconds))
        run = os.path.join(root, "dyn", "run_%d" % k)
        write(os.path.join(run, "evaluation.csv"),
              "sample,seed,fitness,preys,bootstrap,failed\n" +
              "".join("%d,%d,%r,%d,0.001,0\n" % (i, 100 + i, p + 0.001, p)
                      for i, p in enumerate(preys)))
        write(os.path.join(run, "generations.csv"),
              "generation,best,mean,worst,sd,evaluations,failed,seconds\n" +
              "".join("%d,1,0.5,0,0.5,%d,0,%r\n" % (g, 120 * (g + 1), s)
                      for g, s in enumerate(per_generation)))
        if configs:
            write(os.path.join(run, "config.yaml"), CONFIG % k)
    write(os.path.join(root, "runs.csv"), "\n".join(runs) + "\n")


def read_rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


class ScaleAndRescaling(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.mkdtemp()
        self.addCleanup(shutil.rmtree, self.tmp)

    def report(self, campaign):
        out = os.path.join(self.tmp, "report")
        with contextlib.redirect_stdout(io.StringIO()):
            code = swarmsense_report.main([campaign, "--out", out])
        self.assertEqual(code, 0)
        return out

    def test_scale_table_and_rescaled_counts(self):
        campaign = os.path.join(self.tmp, "campaign")
        make_campaign(campaign)
        out = self.report(campaign)
        scale = read_rows(os.path.join(out, "scale.csv"))
        self.assertEqual(len(scale), 1)
        row = scale[0]
        # ours beside the thesis' experiment A: 100 genomes, 1,000 generations, 10 samples,
        # 3,000 steps = 300 s, 30 runs, 100 post-evaluation samples
        expected = {"setup": "dyn", "experiment": "A (ch. 3)",
                    "population": "40", "thesis_population": "100",
                    "generations": "2", "thesis_generations": "1000",
                    "samples": "3", "thesis_samples": "10",
                    "steps": "1500", "thesis_steps": "3000",
                    "trial_s": "150", "thesis_trial_s": "300",
                    "runs": "2", "thesis_runs": "30",
                    "post_samples": "2", "thesis_post_samples": "100",
                    "task_factor": "2.0", "settings_from": "config.yaml"}
        self.assertEqual({k: row[k] for k in expected}, expected)
        # 10.5 + 20.25 s of runs.csv; 5 + 5.5 + 10 + 10.25 s of generations.csv
        self.assertEqual(float(row["evolution_seconds"]), 30.75)
        self.assertEqual(float(row["generations_seconds"]), 30.75)

        perf = read_rows(os.path.join(out, "performance.csv"))[0]
        # as counted: run means 2 and 4 -> 3 +- sqrt(2); best run (2): 4, 4 -> 4 +- 0
        self.assertAlmostEqual(float(perf["task_runs_mean"]), 3.0, places=12)
        self.assertAlmostEqual(float(perf["task_runs_sd"]), math.sqrt(2), places=12)
        # rescaled x 3000 / 1500 = 2: run means 4 and 8 -> 6 +- sqrt(8); best run 8 +- 0
        self.assertEqual(float(perf["task_factor"]), 2.0)
        self.assertAlmostEqual(float(perf["task_runs_rescaled_mean"]), 6.0, places=12)
        self.assertAlmostEqual(float(perf["task_runs_rescaled_sd"]), math.sqrt(8), places=12)
        self.assertAlmostEqual(float(perf["task_best_rescaled_mean"]), 8.0, places=12)
        self.assertEqual(float(perf["task_best_rescaled_sd"]), 0.0)
        # fitness is not rescaled: the best run's mean as post-evaluated
        self.assertAlmostEqual(float(perf["best_mean"]), 4.001, places=12)

        # the rescaled columns say so, with the factor, in markdown and on the page
        with open(os.path.join(out, "performance.md")) as f:
            markdown = f.read()
        self.assertIn("task_runs RESCALED x 2 mean ± sd", markdown)
        self.assertIn("| 6 ± 2.828 |", markdown)
        with open(os.path.join(out, "index.html")) as f:
            page = f.read()
        self.assertIn("id='scale'", page)
        self.assertLess(page.index("id='scale'"), page.index("<h2>Tables</h2>"))
        self.assertIn("40 / 100", page)
        self.assertIn("1500 / 3000", page)
        self.assertIn("RESCALED x 2", page)
        self.assertIn("--threads 2 (log.txt)", page)
        self.assertIn("30.75 s", page)
        with open(os.path.join(out, "scale.md")) as f:
            self.assertIn("| dyn | foraging | A (ch. 3) | 40 / 100 | 2 / 1000 | 3 / 10 | "
                          "1500 / 3000 | 150 / 300 | 2 / 30 | 2 / 100 | 2 |", f.read())

    def test_scale_from_campaign_yaml_without_run_configs(self):
        # without the runs' config.yaml the campaign's overrides give the scale; the control
        # step is not among them, so the trial's seconds and the factor stay unknown and
        # nothing is rescaled
        campaign = os.path.join(self.tmp, "campaign")
        make_campaign(campaign, configs=False)
        out = self.report(campaign)
        row = read_rows(os.path.join(out, "scale.csv"))[0]
        self.assertEqual((row["population"], row["steps"], row["trial_s"], row["task_factor"],
                          row["settings_from"]), ("40", "1500", "", "", "campaign.yaml"))
        perf = read_rows(os.path.join(out, "performance.csv"))[0]
        self.assertEqual((perf["task_factor"], perf["task_runs_rescaled_mean"]), ("", ""))

    def test_other_evaluations_beside_the_thesis(self):
        # the best run (2) post-evaluated in its own config at the thesis' 3,000 steps (preys
        # 20 and 26: mean 23, factor 1, beside the thesis' 25.00), and in a config of 1,000
        # steps the thesis has no value for (preys 5, 6 and 10: mean 7, factor 3, rescaled 21)
        campaign = os.path.join(self.tmp, "campaign")
        make_campaign(campaign)
        run = os.path.join(campaign, "dyn", "run_2")
        header = "sample,seed,fitness,preys,bootstrap,failed\n"
        write(os.path.join(run, "evaluation_dynamic.csv"),
              header + "0,1,20.5,20,0.5,0\n1,2,26.5,26,0.5,0\n")
        write(os.path.join(run, "evaluation_dynamic_summary.yaml"),
              '# post-evaluation of best.txt\nconfig: "configs/foraging/dynamic.yaml"\n'
              "trial_steps: 3000\nsamples: 2\n")
        write(os.path.join(run, "evaluation_short.csv"),
              header + "0,1,5,5,0,0\n1,2,6,6,0,0\n2,3,10,10,0,0\n")
        write(os.path.join(run, "evaluation_short_summary.yaml"),
              'config: "short.yaml"\ntrial_steps: 1000\n')
        out = self.report(campaign)
        rows = read_rows(os.path.join(out, "other_evaluations.csv"))
        self.assertEqual([(r["run"], r["file"], r["config"], r["trial_steps"]) for r in rows],
                         [("2", "evaluation_dynamic.csv", "configs/foraging/dynamic.yaml", "3000"),
                          ("2", "evaluation_short.csv", "short.yaml", "1000")])
        own, short = rows
        self.assertEqual((own["best_run"], own["samples"], own["task"]), ("1", "2", "preys"))
        self.assertAlmostEqual(float(own["mean"]), 23.5, places=12)
        self.assertAlmostEqual(float(own["task_mean"]), 23.0, places=12)
        self.assertAlmostEqual(float(own["task_sd"]), math.sqrt(18), places=12)
        self.assertEqual((float(own["task_factor"]), float(own["task_rescaled_mean"])), (1.0, 23.0))
        self.assertEqual((own["thesis_task_mean"], own["thesis_task_sd"]), ("25.0", "2.29"))
        self.assertEqual((float(short["task_factor"]), float(short["task_rescaled_mean"])),
                         (3.0, 21.0))
        self.assertEqual((short["thesis_task_mean"], short["thesis_source"]), ("", ""))
        with open(os.path.join(out, "other_evaluations.md")) as f:
            self.assertIn("| 23 ± 4.243 |", f.read())


if __name__ == "__main__":
    unittest.main()
