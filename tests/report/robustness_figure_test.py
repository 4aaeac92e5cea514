"""report/robustness_figure.py on hand-made robustness CSVs: parsing, the axis, refusals, files."""

import os
import tempfile
import unittest

import robustness_figure as rf

HEADER = "key,level,samples,failed,mean,sd,median,drop_percent,u,p,effect\n"


def write(folder, name, key, rows):
    os.makedirs(os.path.join(folder, name), exist_ok=True)
    path = os.path.join(folder, name, "robustness.csv")
    with open(path, "w") as f:
        f.write(HEADER)
        for level, mean, sd, p in rows:
            f.write("%s,%s,10,0,%r,%r,%r,0,50,%r,0\n" % (key, level, mean, sd, mean, p))
    return path


class RobustnessFigureTest(unittest.TestCase):
    def test_reads_levels_means_sds_and_p(self):
        with tempfile.TemporaryDirectory() as d:
            path = write(d, "collective", "communication.loss", [("0", 2.0, 0.5, 1.0), ("0.5", 1.25, 0.25, 0.01)])
            key, points = rf.read_sweep(path)
            self.assertEqual(key, "communication.loss")
            self.assertEqual(points, [("0", 2.0, 0.5, 1.0), ("0.5", 1.25, 0.25, 0.01)])

    def test_numeric_levels_or_categories(self):
        self.assertEqual(rf.numeric_levels([("k", [("0", 1, 0, 1), ("0.25", 1, 0, 1)])]), [[0.0, 0.25]])
        self.assertIsNone(rf.numeric_levels([("k", [("dead", 1, 0, 1), ("stuck", 1, 0, 1)])]))

    def test_refuses_a_foreign_csv_and_mixed_keys(self):
        with tempfile.TemporaryDirectory() as d:
            bad = os.path.join(d, "bad.csv")
            with open(bad, "w") as f:
                f.write("fidelity,samples\nkinematic,3\n")
            self.assertEqual(rf.main([bad, "--out", os.path.join(d, "fig")]), 2)
            a = write(d, "a", "communication.loss", [("0", 1.0, 0.1, 1.0), ("1", 0.5, 0.1, 0.2)])
            b = write(d, "b", "robots.stop_fraction", [("0", 1.0, 0.1, 1.0), ("1", 0.5, 0.1, 0.2)])
            self.assertEqual(rf.main([a, b, "--out", os.path.join(d, "fig")]), 2)
            self.assertEqual(rf.main([a, "--label", "x", "--label", "y", "--out", os.path.join(d, "fig")]), 2)
            self.assertFalse(os.path.exists(os.path.join(d, "fig.png")))

    def test_two_setups_on_one_figure(self):
        with tempfile.TemporaryDirectory() as d:
            a = write(d, "collective", "communication.loss", [("0", 2.0, 0.5, 1.0), ("0.5", 1.0, 0.25, 0.001)])
            b = write(d, "onboard", "communication.loss", [("0", 1.0, 0.5, 1.0), ("0.5", 1.0, 0.5, 0.9)])
            out = os.path.join(d, "loss")
            self.assertEqual(rf.main([a, b, "--out", out]), 0)
            with open(out + ".png", "rb") as f:
                self.assertEqual(f.read(8), b"\x89PNG\r\n\x1a\n")
            with open(out + ".svg") as f:
                svg = f.read()
            self.assertIn("collective", svg)
            self.assertIn("onboard", svg)


if __name__ == "__main__":
    unittest.main()
