"""The report's figure choices (report/report_figures.py) checked by hand: one histogram bin
per integer for counts, and one colour per setup in every figure. Run as report_stats_test.py
is (report_stats_test.sh)."""

import unittest

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from report_figures import histogram_bins, variant_order  # noqa: E402


class HistogramBins(unittest.TestCase):
    def test_integer_counts_get_one_bin_each(self):
        # the run of issue 34: 8 preys 18 times, 9 preys 14 times; bins centred on 5..11
        counts = [5] * 2 + [6] * 5 + [7] * 9 + [8] * 18 + [9] * 14 + [10] * 3 + [11] * 1
        bins = histogram_bins(counts)
        self.assertEqual(bins, [4.5, 5.5, 6.5, 7.5, 8.5, 9.5, 10.5, 11.5])
        heights, _, _ = plt.hist(counts, bins=bins)
        plt.close("all")
        self.assertEqual(list(heights), [2, 5, 9, 18, 14, 3, 1])  # 8 is the mode, whole
        # integers written as floats (fitness = preys + a bootstrap of 0) count too
        self.assertEqual(histogram_bins([3.0, 4.0, 4.0]), [2.5, 3.5, 4.5])

    def test_fractions_and_wide_ranges_keep_the_old_rule(self):
        self.assertEqual(histogram_bins([0.5, 1.25, 2.0] * 20), 15)  # 60 values / 4
        self.assertEqual(histogram_bins(list(range(0, 100))), 25)    # 100 integers: too many
        self.assertEqual(histogram_bins([1.5]), 5)


class Setup:
    def __init__(self, name, variant):
        self.name, self.variant = name, variant


class VariantColours(unittest.TestCase):
    def test_a_variant_has_its_first_setups_colour(self):
        # experiment B's order: onboard C0, ideal C1, collective C2 in every figure per setup;
        # sorted by name the complexity figure used to give collective C0, ideal C1, onboard C2
        setups = [Setup("onboard", "onboard"), Setup("ideal", "ideal"),
                  Setup("collective", "collective"), Setup("onboard_h20", "onboard")]
        self.assertEqual(variant_order(setups),
                         [("onboard", "C0", 0), ("ideal", "C1", 1), ("collective", "C2", 2)])


if __name__ == "__main__":
    unittest.main()
