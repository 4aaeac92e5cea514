"""The scenarios as the swarmsense binary registers them (scenarios/registry.cc), read once
from `swarmsense scenarios --json`: what each one's fitness counts (the figures' axes) and the
term of evaluation.csv its tables show beside the fitness. The report keeps no list of its own,
so a new scenario's row is all it needs.
"""

import json
import subprocess

from campaign_data import DataError
from gap_per_generation import swarmsense_binary

_ROWS = {}  # binary -> {name: row}, each binary asked once


def rows(binary=None):
    """{name: {"name", "description", "fidelities", "fitness_unit", "task_term"}} of `binary`
    (default: the one running the report, else the source folder's build); DataError when there
    is none or it does not answer."""
    binary = binary or swarmsense_binary()
    if not binary:
        raise DataError("no swarmsense binary to ask for its scenarios (`swarmsense scenarios "
                        "--json`): run `swarmsense report`, or set SWARMSENSE_EXE")
    if binary not in _ROWS:
        done = subprocess.run([binary, "scenarios", "--json"], stdout=subprocess.PIPE,
                              stderr=subprocess.PIPE, universal_newlines=True)
        try:
            if done.returncode != 0:
                raise ValueError(done.stderr.strip() or "exit %d" % done.returncode)
            _ROWS[binary] = {row["name"]: row for row in json.loads(done.stdout)}
        except (ValueError, KeyError, TypeError) as error:
            raise DataError("%s scenarios --json: %s" % (binary, error))
    return _ROWS[binary]


def fitness_unit(scenario):
    """What the scenario's fitness counts ("preys consumed + bootstrap"); "" when its row says
    nothing or no scenario has that name."""
    return rows().get(scenario, {}).get("fitness_unit", "")


def task_term(scenario):
    """The evaluation.csv term shown beside the scenario's fitness ("preys"), or ""."""
    return rows().get(scenario, {}).get("task_term", "")
