"""The report's per-scenario labels come from the binary's table (report/scenario_table.py,
`swarmsense scenarios --json`): the values the report's own dictionaries held before, and a
clear DataError when there is no binary or it does not answer. Run as report_stats_test.py is
(report_stats_test.sh, which sets SWARMSENSE_EXE)."""

import os
import stat
import tempfile
import unittest

import scenario_table
from campaign_data import DataError


class ScenarioTableTest(unittest.TestCase):
    def test_the_binarys_rows(self):
        # report_stats_test.sh sets SWARMSENSE_EXE to the binary under test
        self.assertEqual(scenario_table.fitness_unit("foraging"), "preys consumed + bootstrap")
        self.assertEqual(scenario_table.fitness_unit("predator_prey"),
                         "preys per robot + bootstrap")
        self.assertEqual(scenario_table.fitness_unit("nest_foraging"), "units foraged + bootstrap")
        self.assertEqual(scenario_table.task_term("foraging"), "preys")
        self.assertEqual(scenario_table.task_term("predator_prey"), "preys")
        self.assertEqual(scenario_table.task_term("nest_foraging"), "foraged")
        # the intruder task's row says neither; an unknown name has no row
        self.assertEqual(scenario_table.fitness_unit("intruder"), "")
        self.assertEqual(scenario_table.task_term("intruder"), "")
        self.assertEqual(scenario_table.task_term("no_such_task"), "")
        self.assertEqual(scenario_table.rows()["intruder"]["fidelities"], ["kinematic", "aquatic"])

    def test_a_binary_that_fails(self):
        with tempfile.TemporaryDirectory() as tmp:
            fake = os.path.join(tmp, "swarmsense")
            with open(fake, "w") as f:
                f.write("#!/bin/sh\necho \"swarmsense: unknown command 'scenarios'\" >&2\nexit 2\n")
            os.chmod(fake, stat.S_IRWXU)
            with self.assertRaises(DataError) as caught:
                scenario_table.rows(fake)
            self.assertEqual(str(caught.exception),
                             "%s scenarios --json: swarmsense: unknown command 'scenarios'" % fake)

    def test_no_binary(self):
        found = scenario_table.swarmsense_binary
        scenario_table.swarmsense_binary = lambda: None
        try:
            with self.assertRaises(DataError) as caught:
                scenario_table.rows()
            self.assertIn("set SWARMSENSE_EXE", str(caught.exception))
        finally:
            scenario_table.swarmsense_binary = found


if __name__ == "__main__":
    unittest.main()
