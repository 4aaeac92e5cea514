"""The transfer study's tables (report/transfer_study.py) on hand-made card rows: the drops,
fitness means and the runs that lose or gain, counted by hand; a damaged card names its line.
Run with report/ on PYTHONPATH (report_stats_test.sh runs every *_test.py here)."""

import os
import shutil
import tempfile
import unittest

import transfer_study
from checked_csv import InputProblem


def row(setup, run, target, kind, mean, drop, a12, p):
    return {"setup": setup, "run": run, "target": target, "kind": kind, "mean": mean, "sd": 1.0,
            "drop": drop, "a12": a12, "a12_low": a12, "a12_high": a12, "p": p}


class Run:
    def __init__(self, folder, number):
        self.dir, self.run = folder, number


class Setup:
    name = "dyn"


class BreakRowsTest(unittest.TestCase):
    def test_counts_by_hand(self):
        rows = [row("dyn", 1, "kinematic", "fidelity", 10, 0, 0.5, 1),
                row("dyn", 1, "wheeled", "fidelity", 9, 0.1, 0.2, 0.01),   # loses
                row("dyn", 2, "kinematic", "fidelity", 20, 0, 0.5, 1),
                row("dyn", 2, "wheeled", "fidelity", 10, 0.5, 0.3, 0.2),   # not significant
                row("dyn", 3, "kinematic", "fidelity", 30, 0, 0.5, 1),
                row("dyn", 3, "wheeled", "fidelity", 21, 0.3, 0.7, 0.04),  # gains
                row("fix", 1, "wheeled", "fidelity", 4, -0.25, 0.9, 0.001)]
        out = transfer_study.break_rows(rows)
        self.assertEqual([(r["setup"], r["target"]) for r in out],
                         [("dyn", "kinematic"), ("dyn", "wheeled"), ("fix", "wheeled")])
        wheeled = out[1]
        self.assertEqual(wheeled["runs"], 3)
        self.assertAlmostEqual(wheeled["mean"], 40 / 3)
        self.assertAlmostEqual(wheeled["mean_drop"], 0.3)
        self.assertAlmostEqual(wheeled["median_drop"], 0.3)
        self.assertEqual((wheeled["runs_losing"], wheeled["runs_gaining"]), (1, 1))
        self.assertEqual((out[0]["runs_losing"], out[0]["runs_gaining"]), (0, 0))
        self.assertEqual((out[2]["runs_losing"], out[2]["runs_gaining"]), (0, 1))


class Named:
    def __init__(self, name):
        self.name = name


def home_card(home, kinematic, wheeled, realities):
    return {"evolved_in": home, "kinematic": kinematic, "wheeled": wheeled,
            "pseudo_realities": realities}


class DropsBySetupTest(unittest.TestCase):
    def test_groups_in_first_seen_order(self):
        rows = [row("fix", 1, "wheeled", "fidelity", 1, 0.25, 0.5, 1),
                row("dyn", 1, "wheeled", "fidelity", 1, 0.5, 0.5, 1),
                row("fix", 2, "wheeled", "fidelity", 1, -0.25, 0.5, 1),
                row("fix", 1, "aquatic", "fidelity", 1, 0.75, 0.5, 1)]
        drops = transfer_study.drops_by_setup(rows)
        self.assertEqual(list(drops), ["fix", "dyn"])
        self.assertEqual(drops["fix"], {"wheeled": [0.25, -0.25], "aquatic": [0.75]})


class PairRowsTest(unittest.TestCase):
    def test_pairs_by_hand(self):
        cards = {"kin": [home_card("kinematic", 10, 1, 7), home_card("kinematic", 11, 2, 8)],
                 "whe": [home_card("wheeled", 0, 3, 0), home_card("wheeled", 0, 4, 0)],
                 "ran": [home_card("kinematic", 9, 5, 5), home_card("kinematic", 8, 6, 6)]}
        rows = transfer_study.pair_rows([Named("kin"), Named("whe"), Named("ran")], cards)
        got = {(r["first"], r["second"], r["target"]): r for r in rows}
        # kin and whe evolved in different fidelities: their realities are not compared
        self.assertEqual(sorted(got), [
            ("kin", "ran", "kinematic"), ("kin", "ran", "pseudo_realities"), ("kin", "ran", "wheeled"),
            ("kin", "whe", "kinematic"), ("kin", "whe", "wheeled"),
            ("whe", "ran", "kinematic"), ("whe", "ran", "wheeled")])
        # wheeled: whe's 3, 4 above kin's 1, 2 in all 4 pairs; exact two-sided p = 2 / 6
        wheeled = got[("kin", "whe", "wheeled")]
        self.assertEqual((wheeled["mean_first"], wheeled["mean_second"]), (1.5, 3.5))
        self.assertEqual((wheeled["u"], wheeled["a12"]), (4.0, 1.0))
        self.assertAlmostEqual(wheeled["p"], 1 / 3)
        # the realities: ran's 5, 6 below kin's 7, 8: A12 0
        self.assertEqual(got[("kin", "ran", "pseudo_realities")]["a12"], 0.0)


class RunCardRowsTest(unittest.TestCase):
    def setUp(self):
        self.root = tempfile.mkdtemp()

    def tearDown(self):
        shutil.rmtree(self.root)

    def write(self, text):
        with open(os.path.join(self.root, "transfer_card.csv"), "w") as f:
            f.write("target,kind,mean,sd,drop,a12,a12_low,a12_high,p\n" + text)

    def test_reads_every_row_as_numbers(self):
        self.write("kinematic,fidelity,12.5,2,0,0.5,0.5,0.5,1\n"
                   "reality_01,pseudo_reality,10,2,0.2,0.25,0.1,0.4,0.003\n")
        rows = transfer_study.run_card_rows(Setup(), Run(self.root, 7))
        self.assertEqual(len(rows), 2)
        self.assertEqual((rows[1]["setup"], rows[1]["run"], rows[1]["target"]),
                         ("dyn", 7, "reality_01"))
        self.assertEqual((rows[1]["mean"], rows[1]["drop"], rows[1]["p"]), (10.0, 0.2, 0.003))

    def test_a_damaged_card_names_its_line(self):
        self.write("kinematic,fidelity,12.5,2,0,0.5,0.5,0.5,1\nwheeled,fidelity,x,2,0,0.5,0.5,0.5,1\n")
        with self.assertRaises(InputProblem) as e:
            transfer_study.run_card_rows(Setup(), Run(self.root, 1))
        self.assertIn("transfer_card.csv:3", str(e.exception))


if __name__ == "__main__":
    unittest.main()
