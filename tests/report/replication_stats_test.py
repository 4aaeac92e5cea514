"""The replication's statistics (report/replication_stats.py) and the variant configs of
scripts/replication/post_evaluate_runs.py on values a person can check by hand."""

import math
import os
import sys
import unittest

from replication_stats import a12_interval, holm, paired_difference_interval, wilcoxon_p

sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.dirname(
    os.path.abspath(__file__)))), "scripts", "replication"))
from post_evaluate_runs import set_key  # noqa: E402


class HolmByHand(unittest.TestCase):
    def test_two_claims(self):
        # sorted 0.01, 0.04: 2 x 0.01 = 0.02, then max(0.02, 1 x 0.04) = 0.04
        self.assertEqual(holm([0.04, 0.01]), [0.04, 0.02])
        # 0.02 -> 0.04; 0.03 -> max(0.04, 0.03) = 0.04: the step-down never decreases
        self.assertEqual(holm([0.03, 0.02]), [0.04, 0.04])
        # three claims, capped at 1: 3 x 0.5 = 1.5 -> 1
        self.assertEqual(holm([0.5, 0.6, 0.7]), [1.0, 1.0, 1.0])


class WilcoxonByHand(unittest.TestCase):
    def test_every_pair_the_same_way(self):
        # 5 positive differences 1..5 (distinct ranks): W- = 0, exact P(W- = 0) = 1 / 2^5,
        # two-sided 2 / 32 = 0.0625: 5 pairs can never reach 0.05
        self.assertAlmostEqual(wilcoxon_p([2, 4, 6, 8, 10], [1, 2, 3, 4, 5]), 0.0625, places=12)
        # 6 pairs: 2 / 64 = 0.03125
        self.assertAlmostEqual(wilcoxon_p([2, 4, 6, 8, 10, 12], [1, 2, 3, 4, 5, 6]), 0.03125,
                               places=12)

    def test_all_ties_is_nan(self):
        self.assertTrue(math.isnan(wilcoxon_p([1, 2], [1, 2])))


class BootstrapByHand(unittest.TestCase):
    def test_separated_groups_have_a12_one_in_every_resample(self):
        self.assertEqual(a12_interval([4, 5, 6], [1, 2, 3], resamples=200), (1.0, 1.0))

    def test_constant_differences_have_a_point_interval(self):
        self.assertEqual(paired_difference_interval([3, 4, 5], [2, 3, 4], resamples=200),
                         (1.0, 1.0, 1.0))

    def test_interval_holds_the_estimate(self):
        mean, low, high = paired_difference_interval([1, 5, 2, 8, 3], [0, 1, 2, 3, 4])
        self.assertAlmostEqual(mean, (1 + 4 + 0 + 5 - 1) / 5, places=12)
        self.assertLess(low, mean)
        self.assertGreater(high, mean)


class VariantConfigByHand(unittest.TestCase):
    TEXT = "scenario: foraging\nseed: 4\ntrial:\n  steps: 3000\n  control_dt: 0.1\n" \
           "jbot_compat:\n  output_accumulation: false\n"

    def test_replaces_a_key_in_its_section_only(self):
        text = set_key(self.TEXT, "trial.steps", "5000")
        self.assertIn("trial:\n  steps: 5000\n  control_dt: 0.1\n", text)
        self.assertEqual(set_key(self.TEXT, "seed", "10004").count("seed: 10004"), 1)

    def test_adds_a_missing_key_and_a_missing_section(self):
        text = set_key(self.TEXT, "jbot_compat.stop_while_picking", "true")
        self.assertIn("jbot_compat:\n  stop_while_picking: true\n  output_accumulation: false",
                      text)
        text = set_key(self.TEXT, "communication.range", "3")
        self.assertTrue(text.endswith("communication:\n  range: 3\n"))


if __name__ == "__main__":
    unittest.main()
