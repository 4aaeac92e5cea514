"""Mann-Whitney U of the report (report/report_stats.py) on samples small enough to check by
hand. Run: /usr/bin/python3 -m unittest discover -s tests/report -p '*_test.py'
(with report/ on PYTHONPATH; report_stats_test.sh does both)."""

import math
import unittest

from report_stats import mann_whitney, mean_sd


class MannWhitneyByHand(unittest.TestCase):
    def test_separated_samples(self):
        # x = 1, 2, 3 all below y = 4, 5, 6: U_x = 0; exact two-sided p = 2 * P(U <= 0) =
        # 2 * 1 / C(6, 3) = 2 / 20 = 0.1; A12 = 0, r = -1
        t = mann_whitney([1, 2, 3], [4, 5, 6])
        self.assertEqual(t["u"], 0.0)
        self.assertAlmostEqual(t["p"], 0.1, places=12)
        self.assertEqual(t["a12"], 0.0)
        self.assertEqual(t["r"], -1.0)
        # the other way round: U = 9 = n1 n2, same p, A12 = 1
        t = mann_whitney([4, 5, 6], [1, 2, 3])
        self.assertEqual((t["u"], t["a12"], t["r"]), (9.0, 1.0, 1.0))
        self.assertAlmostEqual(t["p"], 0.1, places=12)

    def test_interleaved_samples(self):
        # x = 1, 3, 5 vs y = 2, 4, 6: x beats y in (3 > 2), (5 > 2), (5 > 4): U = 3.
        # The 20 rank splits give U = 0..9 with counts 1, 1, 2, 3, 3, 3, 3, 2, 1, 1, so
        # P(U <= 3) = 7 / 20 and the two-sided p = 0.7; A12 = 3 / 9
        t = mann_whitney([1, 3, 5], [2, 4, 6])
        self.assertEqual(t["u"], 3.0)
        self.assertAlmostEqual(t["p"], 0.7, places=12)
        self.assertAlmostEqual(t["a12"], 1 / 3, places=12)
        self.assertAlmostEqual(t["r"], -1 / 3, places=12)

    def test_ties_use_the_corrected_normal_approximation(self):
        # x = 1, 2, 2 vs y = 2, 3, 4: 1 beats nothing, each 2 ties the y 2 (1/2): U = 1.
        # mu = n1 n2 / 2 = 4.5; one tie group of 3 among n = 6:
        # sigma^2 = n1 n2 / 12 * (n + 1 - (3^3 - 3) / (n (n - 1))) = 0.75 * (7 - 0.8) = 4.65;
        # z = (|U - mu| - 1/2) / sigma (continuity correction); p = erfc(z / sqrt 2)
        t = mann_whitney([1, 2, 2], [2, 3, 4])
        self.assertEqual(t["u"], 1.0)
        z = (abs(1 - 4.5) - 0.5) / math.sqrt(4.65)
        self.assertAlmostEqual(t["p"], math.erfc(z / math.sqrt(2)), places=12)
        self.assertAlmostEqual(t["p"], 0.16416, places=5)
        self.assertAlmostEqual(t["a12"], 1 / 9, places=12)

    def test_sample_sizes_and_empty_samples(self):
        t = mann_whitney([1.5, 2.5], [1, 2, 3, 4])
        # 1.5 beats 1; 2.5 beats 1, 2: U = 3 of n1 n2 = 8
        self.assertEqual((t["n1"], t["n2"], t["u"]), (2, 4, 3.0))
        with self.assertRaises(ValueError):
            mann_whitney([], [1.0])


class Summaries(unittest.TestCase):
    def test_mean_and_sample_sd(self):
        # 2, 4, 4, 4, 5, 5, 7, 9: mean 5, squares 32, sd = sqrt(32 / 7)
        mean, sd = mean_sd([2, 4, 4, 4, 5, 5, 7, 9])
        self.assertEqual(mean, 5.0)
        self.assertAlmostEqual(sd, math.sqrt(32 / 7), places=12)
        self.assertEqual(mean_sd([3.0]), (3.0, 0.0))


if __name__ == "__main__":
    unittest.main()
