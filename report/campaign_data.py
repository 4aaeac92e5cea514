"""Reading a campaign folder: only the documented CSV outputs (README, "Campaigns")."""

import csv
import os


class Setup:
    """One row of setups.csv, with its runs (rows of runs.csv) and the files they point to."""

    def __init__(self, row, campaign_dir):
        self.name = row["setup"]
        self.config = row["config"]
        self.scenario = row["scenario"]
        self.variant = row["variant"]
        self.hidden = row["hidden"]
        self.genes = int(row["genes"])
        self.best_run = int(row["best_run"])
        self.trace = _path(campaign_dir, row["trace"])
        self.video = _path(campaign_dir, row["video"])
        self.runs = []

    def run_means(self):
        """Post-evaluated mean fitness of each run's best genome."""
        return [run.mean for run in self.runs]

    def best(self):
        """The setup's best run."""
        return next(run for run in self.runs if run.run == self.best_run)


class Run:
    """One row of runs.csv; evaluation.csv and generations.csv read on demand."""

    def __init__(self, row, campaign_dir):
        self.run = int(row["run"])
        self.seed = int(row["seed"])
        self.mean = float(row["mean"])
        self.sd = float(row["sd"])
        self.samples = int(row["samples"])
        self.failed = int(row["failed"])
        self.best_fitness = float(row["best_fitness"])
        self.dir = _path(campaign_dir, row["run_dir"])

    def evaluation(self):
        """Rows of the run's evaluation.csv, numbers as floats."""
        return read_numeric_csv(os.path.join(self.dir, "evaluation.csv"))

    def generations(self):
        """Rows of the run's generations.csv, numbers as floats."""
        return read_numeric_csv(os.path.join(self.dir, "generations.csv"))


def _path(campaign_dir, relative):
    return os.path.join(campaign_dir, relative) if relative else ""


def read_csv(path):
    """Rows of a CSV file with a header, as dicts of text."""
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def read_numeric_csv(path):
    """Rows of a CSV file of numbers, as dicts of floats."""
    return [{k: float(v) for k, v in row.items()} for row in read_csv(path)]


def load_campaign(campaign_dir):
    """The setups of a finished campaign, in campaign order, each with its runs."""
    setups = [Setup(row, campaign_dir) for row in read_csv(os.path.join(campaign_dir, "setups.csv"))]
    by_name = {s.name: s for s in setups}
    for row in read_csv(os.path.join(campaign_dir, "runs.csv")):
        by_name[row["setup"]].runs.append(Run(row, campaign_dir))
    return setups
