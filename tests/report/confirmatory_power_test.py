"""The confirmatory campaigns' power analysis (report/confirmatory_power.py) on cases whose
answer follows from the exact Wilcoxon signed-rank distribution by hand."""

import unittest

import numpy as np

from confirmatory_power import power, smallest_n, wilcoxon_rejects


def separated(n, rng):
    """Every pair the same way, distinct differences 1..n: W- = 0, exact p = 2 / 2^n."""
    return np.arange(1.0, n + 1) * 2, np.arange(1.0, n + 1)


class ExactFloorByHand(unittest.TestCase):
    def test_six_pairs_never_reach_the_holm_first_level(self):
        # 2 / 64 = 0.031 > 0.025; 7 pairs: 2 / 128 = 0.0156 < 0.025
        self.assertFalse(wilcoxon_rejects(*separated(6, None), 0.025))
        self.assertTrue(wilcoxon_rejects(*separated(7, None), 0.025))

    def test_the_wrong_direction_never_counts(self):
        x, y = separated(10, None)
        self.assertFalse(wilcoxon_rejects(y, x, 0.025))

    def test_smallest_n_of_a_certain_effect_is_the_floor(self):
        # power is 0 below 7 pairs and 1 from 7 on, so the scan from 6 stops at 7 with power 1
        self.assertEqual(power(separated, 6, 3, None, 0.025), 0.0)
        self.assertEqual(smallest_n(separated, 3, 28, 0, 0.025), (7, 1.0))


if __name__ == "__main__":
    unittest.main()
