"""The report's transfer section (report/transfer_tables.py) on a hand-made campaign of
experiment A: setups dyn (dynamic), fix (fixed) and gen (genome), 4 runs each, every run with a
transfer card whose means are set so that every ordering and tau is counted by hand. Run with
report/ on PYTHONPATH (report_stats_test.sh runs every *_test.py here)."""

import os
import shutil
import tempfile
import unittest

import transfer_tables

HEADER = "target,kind,mean,sd,drop,a12,a12_low,a12_high,p\n"

# run k (0..3) of each setup: its mean in kinematic (evolved in), wheeled, aquatic, and its
# two realities' means
#   kinematic: dyn 10..13, fix 1..4,  gen 5..8   ranking dyn > gen > fix
#   wheeled:   dyn 1..4,   fix 10..13, gen 5..8  ranking fix > gen > dyn: tau -1
#   aquatic:   dyn 10..13, fix 5..8,  gen 1..4   dyn > fix > gen: 2 pairs agree, 1 not: tau 1/3
#   realities: dyn 9..12,  fix 2..5,  gen 4..7   (means of r - 1 and r + 1): tau 1
MEANS = {
    "dyn": lambda k: (10 + k, 1 + k, 10 + k, 9 + k),
    "fix": lambda k: (1 + k, 10 + k, 5 + k, 2 + k),
    "gen": lambda k: (5 + k, 5 + k, 1 + k, 4 + k),
}


class Run:
    def __init__(self, folder):
        self.dir = folder


class Setup:
    def __init__(self, name, variant, runs):
        self.name, self.scenario, self.variant, self.runs = name, "foraging", variant, runs
        self.own_keys = []


def card(kinematic, wheeled, aquatic, reality):
    rows = [("kinematic", "fidelity", kinematic), ("wheeled", "fidelity", wheeled),
            ("aquatic", "fidelity", aquatic), ("reality_01", "pseudo_reality", reality - 1),
            ("reality_02", "pseudo_reality", reality + 1)]
    return HEADER + "".join("%s,%s,%r,1,0,0.5,0.5,0.5,1\n" % row for row in rows)


class TransferSectionTest(unittest.TestCase):
    def setUp(self):
        self.root = tempfile.mkdtemp()
        self.setups = []
        for name, variant in (("dyn", "dynamic"), ("fix", "fixed"), ("gen", "genome")):
            runs = []
            for k in range(4):
                folder = os.path.join(self.root, name, "run_%d" % (k + 1))
                os.makedirs(folder)
                with open(os.path.join(folder, "transfer_card.csv"), "w") as f:
                    f.write(card(*MEANS[name](k)))
                runs.append(Run(folder))
            self.setups.append(Setup(name, variant, runs))

    def tearDown(self):
        shutil.rmtree(self.root)

    def test_card_means_and_realities(self):
        c = transfer_tables.read_card(self.setups[0].runs[0].dir)
        self.assertEqual(c, {"evolved_in": "kinematic", "kinematic": 10.0, "wheeled": 1.0,
                             "aquatic": 10.0, "pseudo_realities": 9.0})

    def test_orderings_per_target(self):
        rows = {(r["ordering"], r["target"]): r for r in transfer_tables.ordering_rows(self.setups)}
        # 4 runs against 4, every value of one above every value of the other: U = 16 or 0,
        # exact two-sided p = 2 / C(8, 4) = 2 / 70
        kin = rows[("dyn > fix", "kinematic")]
        self.assertEqual((kin["u"], kin["a12"], kin["holds"]), (16.0, 1.0, "yes"))
        self.assertAlmostEqual(kin["p"], 2 / 70, places=12)
        self.assertEqual((kin["mean_better"], kin["mean_worse"]), (11.5, 2.5))
        wheeled = rows[("dyn > fix", "wheeled")]
        self.assertEqual((wheeled["u"], wheeled["holds"]), (0.0, "no"))  # reversed on wheels
        self.assertAlmostEqual(wheeled["p"], 2 / 70, places=12)
        self.assertEqual(rows[("dyn > fix", "aquatic")]["holds"], "yes")
        self.assertEqual(rows[("dyn > fix", "pseudo_realities")]["holds"], "yes")
        self.assertEqual(rows[("dyn > gen", "wheeled")]["holds"], "no")
        self.assertEqual(rows[("dyn > gen", "pseudo_realities")]["holds"], "yes")
        # targets in order: evolved-in first, realities last; two orderings of experiment A
        order = [r["target"] for r in transfer_tables.ordering_rows(self.setups)][:4]
        self.assertEqual(order, ["kinematic", "aquatic", "wheeled", "pseudo_realities"])
        self.assertEqual(len(rows), 8)

    def test_kendall_tau(self):
        taus = {r["target"]: r for r in transfer_tables.tau_rows(self.setups)}
        self.assertEqual(sorted(taus), ["aquatic", "pseudo_realities", "wheeled"])
        self.assertAlmostEqual(taus["wheeled"]["tau"], -1)
        self.assertAlmostEqual(taus["aquatic"]["tau"], 1 / 3)
        self.assertAlmostEqual(taus["pseudo_realities"]["tau"], 1)
        self.assertEqual(taus["wheeled"]["setups"], 3)

    def test_setup_without_every_card_is_left_out(self):
        os.remove(os.path.join(self.setups[2].runs[3].dir, "transfer_card.csv"))
        cards = transfer_tables.setup_cards(self.setups)
        self.assertEqual(sorted(cards), ["dyn", "fix"])
        self.assertEqual([r["target"] for r in transfer_tables.tau_rows(self.setups)],
                         ["aquatic", "wheeled", "pseudo_realities"])
        # with two setups, aquatic keeps the order (dyn > fix): tau 1
        self.assertAlmostEqual(transfer_tables.tau_rows(self.setups)[0]["tau"], 1)

    def test_damaged_card_is_named(self):
        path = os.path.join(self.setups[0].runs[0].dir, "transfer_card.csv")
        with open(path, "w") as f:
            f.write(HEADER + "kinematic,fidelity,lots,1,0,0.5,0.5,0.5,1\n")
        with self.assertRaisesRegex(Exception, "transfer_card.csv:2: mean 'lots' is not a number"):
            transfer_tables.read_card(self.setups[0].runs[0].dir)


if __name__ == "__main__":
    unittest.main()
