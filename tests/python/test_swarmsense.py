"""The Python module against the command line, on the tiny run python_module_test.sh makes.

SWARMSENSE_TEST_RUN: a run folder evolved for 1 generation, with `evaluate --samples 3` done;
SWARMSENSE_TEST_CONFIG: the config file it was evolved from.
"""
import csv
import os
import unittest

import numpy as np

import swarmsense

RUN = os.environ["SWARMSENSE_TEST_RUN"]
CONFIG = os.environ["SWARMSENSE_TEST_CONFIG"]


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def read_genome(path):
    """The genes of a genome file: the "index value" lines after "genes: N"."""
    with open(path) as f:
        lines = f.read().splitlines()
    start = next(i for i, l in enumerate(lines) if l.startswith("genes:"))
    genes = []
    for line in lines[start + 1:]:
        index, value = line.split("#")[0].split()
        assert int(index) == len(genes), f"{path}: gene {index} out of order"
        genes.append(float(value))
    assert len(genes) == int(lines[start].split(":")[1]), f"{path}: gene count"
    return np.array(genes)


def sequential_mean(values):
    """The mean as evolve sums it: in order, then divided (not numpy's pairwise sum)."""
    total = 0.0
    for v in values:
        total += float(v)
    return total / len(values)


class EvaluateTest(unittest.TestCase):
    def setUp(self):
        self.exp = swarmsense.Experiment.from_run(RUN)

    def test_sizes_follow_the_run(self):
        # the run was evolved with --population 6 --samples 2 --steps 100
        self.assertEqual(self.exp.population, 6)
        self.assertEqual(self.exp.samples, 2)
        self.assertEqual(self.exp.trial_steps, 100)
        self.assertEqual(len(self.exp.gene_names), self.exp.genome_size)
        self.assertEqual(self.exp.conditions, ["all"])

    def test_generation_0_gives_generations_csv(self):
        population = self.exp.initial_population()
        self.assertEqual(population.shape, (6, self.exp.genome_size))
        out = self.exp.evaluate(population, generation=0)
        row = read_csv(os.path.join(RUN, "generations.csv"))[0]
        self.assertEqual(row["generation"], "0")
        # bit-identical: the CSV's numbers carry every digit
        self.assertEqual(max(out["fitness"]), float(row["best"]))
        self.assertEqual(sequential_mean(out["fitness"]), float(row["mean"]))
        self.assertEqual(min(out["fitness"]), float(row["worst"]))
        # each genome's fitness is the mean of its 2 samples; terms per sample
        self.assertEqual(out["sample_fitness"].shape, (6, 2))
        self.assertEqual(out["terms"].shape, (6, 2, len(self.exp.term_names)))
        for g in range(6):
            self.assertEqual(out["fitness"][g], sequential_mean(out["sample_fitness"][g]))
        self.assertFalse(out["failed"].any())

    def test_generation_0_best_is_the_run_s_genome(self):
        # best.txt is generation 0's best (the run has 1 generation)
        out = self.exp.evaluate(read_genome(os.path.join(RUN, "best.txt"))[None, :], generation=0)
        best = read_csv(os.path.join(RUN, "generations.csv"))[0]["best"]
        self.assertEqual(out["fitness"][0], float(best))

    def test_threads_and_generation(self):
        population = self.exp.initial_population()
        one = self.exp.evaluate(population, generation=3, threads=1)
        two = self.exp.evaluate(population, generation=3, threads=2)
        np.testing.assert_array_equal(one["sample_fitness"], two["sample_fitness"])
        # another generation draws other sample seeds
        zero = self.exp.evaluate(population, generation=0, threads=2)
        self.assertTrue(set(zero["seeds"]).isdisjoint(set(one["seeds"])))

    def test_post_evaluate_gives_evaluation_csv(self):
        rows = read_csv(os.path.join(RUN, "evaluation.csv"))
        out = self.exp.post_evaluate(read_genome(os.path.join(RUN, "best.txt")), samples=3)
        self.assertEqual(list(out.keys()), list(rows[0].keys()))
        self.assertEqual(len(out["fitness"]), 3)
        for k, row in enumerate(rows):
            for name, text in row.items():
                value = out[name][k]
                want = int(text) if name in ("sample", "seed", "failed") else float(text)
                self.assertEqual(value, want, f"row {k} column {name}")


class InputErrorTest(unittest.TestCase):
    def test_unknown_key_is_named(self):
        with self.assertRaises(swarmsense.InputError) as caught:
            swarmsense.Experiment(CONFIG, overrides={"trial.stepz": 5})
        self.assertIn("stepz", str(caught.exception))
        self.assertIn(CONFIG, str(caught.exception))
        self.assertIsInstance(caught.exception, ValueError)

    def test_bad_value_is_named(self):
        with self.assertRaises(swarmsense.InputError) as caught:
            swarmsense.Experiment(CONFIG, overrides={"trial.steps": -1})
        self.assertIn("trial.steps", str(caught.exception))

    def test_not_a_run_folder(self):
        with self.assertRaises(swarmsense.InputError) as caught:
            swarmsense.Experiment.from_run(os.path.join(RUN, "missing"))
        self.assertIn("missing", str(caught.exception))

    def test_wrong_genome_shape(self):
        exp = swarmsense.Experiment.from_run(RUN)
        with self.assertRaises(swarmsense.InputError) as caught:
            exp.evaluate(np.zeros((2, exp.genome_size + 1)))
        self.assertIn(f"(N, {exp.genome_size})", str(caught.exception))


if __name__ == "__main__":
    unittest.main()
