"""Which setups of a campaign are the thesis' own (its values and claims are shown beside them)
and which are variants of ours (a scanner, fused estimates, a heterogeneous swarm): only the
campaign's overrides beyond evolution.*, trial.* and controller.* make a setup ours. Run with
report/ on PYTHONPATH (report_stats_test.sh runs every *_test.py here)."""

import os
import tempfile
import unittest

from campaign_data import own_override_keys, read_yaml
from report_tables import mann_whitney_table
from thesis_values import thesis_claim, thesis_result

# the shape of configs/campaigns/dynamic_sensors_a.yaml's effective campaign.yaml
CAMPAIGN = """seed: 1
runs: 2
overrides:
  evolution.population: 40
  trial.steps: 3000
  controller.hidden: 3
setups:
  dynamic_h3:
    config: configs/foraging/dynamic.yaml
    overrides:
      {}
  dynamic_walls_h3:
    config: configs/foraging/dynamic.yaml
    overrides:
      sensors.wall.dynamic: true
  scanner_h3:
    config: configs/foraging/fixed.yaml
    overrides:
      sensors.scanner.rays: 16
      sensors.prey.count: 0
"""


class FakeSetup:
    def __init__(self, variant, own_keys, hidden="3"):
        self.scenario, self.variant, self.hidden, self.own_keys = "foraging", variant, hidden, own_keys


class FakeRun:
    def __init__(self, samples):
        self.samples = samples

    def evaluation(self):
        return [{"fitness": v} for v in self.samples]


class FakeCampaignSetup(FakeSetup):
    """A setup with two runs: run means `means`, the best run's samples `best_samples`."""

    def __init__(self, name, variant, means, best_samples):
        super().__init__(variant, [])
        self.name, self._means, self._best = name, means, FakeRun(best_samples)

    def run_means(self):
        return self._means

    def best(self):
        return self._best


class ClaimLevelTest(unittest.TestCase):
    def test_best_samples_compare_two_controllers_and_carry_no_thesis_claim(self):
        # issue 28: the best run is picked on the very samples the test uses, so only the
        # run-level row may stand beside the thesis' claim
        dynamic = FakeCampaignSetup("dynamic_h3", "dynamic", [3, 4], [5, 6, 7])
        fixed = FakeCampaignSetup("fixed_h6", "fixed", [1, 2], [1, 2, 3])
        rows = {r["level"]: r for r in mann_whitney_table([dynamic, fixed])}
        self.assertEqual(rows["runs"]["thesis"], "dynamic > fixed, p < 0.05")
        self.assertEqual(rows["best_samples"]["thesis"], "")
        # U over the best samples: 5, 6, 7 beat 1, 2, 3 in all 9 pairs
        self.assertEqual(rows["best_samples"]["u"], 9.0)


class ThesisSetupTest(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.mkdtemp()
        path = os.path.join(self.dir, "campaign.yaml")
        with open(path, "w") as f:
            f.write(CAMPAIGN)
        self.campaign = read_yaml(path)

    def test_own_keys_are_the_overrides_beyond_the_scale(self):
        self.assertEqual(own_override_keys(self.campaign, "dynamic_h3"), [])
        self.assertEqual(own_override_keys(self.campaign, "dynamic_walls_h3"), ["sensors.wall.dynamic"])
        self.assertEqual(own_override_keys(self.campaign, "scanner_h3"),
                         ["sensors.prey.count", "sensors.scanner.rays"])

    def test_a_campaign_wide_sensor_override_makes_every_setup_ours(self):
        self.campaign["overrides.sensors.profiles.long_range.range"] = "3"
        self.assertEqual(own_override_keys(self.campaign, "dynamic_h3"), ["sensors.profiles.long_range.range"])

    def test_claims_and_values_only_between_thesis_setups(self):
        dynamic, fixed = FakeSetup("dynamic", []), FakeSetup("fixed", [], hidden="6")
        scanner = FakeSetup("fixed", ["sensors.scanner.rays"], hidden="6")
        self.assertEqual(thesis_claim(dynamic, fixed), "dynamic > fixed, p < 0.05")
        self.assertEqual(thesis_claim(dynamic, scanner), "")
        self.assertEqual(thesis_result(fixed)["fitness"], (23.35, 1.07))
        self.assertIsNone(thesis_result(scanner))


if __name__ == "__main__":
    unittest.main()
