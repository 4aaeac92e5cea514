"""Reading a campaign folder: only the documented CSV outputs (README, "Campaigns").

Every file is read strictly: a missing file or column, a row with too few or too many fields,
a number that is no number, a run of an unknown setup raise DataError naming the file and line,
so that the report stops (exit 2) before it writes anything.
"""

import csv
import os
import re


class DataError(Exception):
    """A missing or damaged campaign file; the message names the file (and line)."""


# the columns a file's header starts with ("..." between: the scenario's terms) and ends with
EVALUATION_HEADER = (["sample", "seed", "fitness"], ["failed"])
GENERATIONS_HEADER = (["generation", "best", "mean", "worst", "sd", "evaluations", "failed",
                       "seconds"], [])
TRACE_HEADER = (["step", "time"], [])
RUNS_HEADER = (["setup", "run", "seed"], [])
SETUPS_HEADER = (["setup", "config"], [])


class Setup:
    """One row of setups.csv, with its runs (rows of runs.csv) and the files they point to."""

    def __init__(self, row, campaign_dir):
        self.name = row["setup"]
        self.config = row["config"]
        self.scenario = row["scenario"]
        self.variant = row["variant"]
        self.hidden = row["hidden"]
        self.genes = _integer(row, "genes")
        self.best_run = _integer(row, "best_run")
        self.trace = _path(campaign_dir, row["trace"])
        self.video = _path(campaign_dir, row["video"])
        self.where = row.where
        self.runs = []
        # the campaign's overrides of this setup beyond its scale (sensors, communication...):
        # a setup with any is a variant of ours, not the thesis' (load_campaign fills them in)
        self.own_keys = []

    def run_means(self):
        """Post-evaluated mean fitness of each run's best genome."""
        return [run.mean for run in self.runs]

    def best(self):
        """The setup's best run."""
        return next(run for run in self.runs if run.run == self.best_run)


class Run:
    """One row of runs.csv; evaluation.csv and generations.csv read on demand."""

    def __init__(self, row, campaign_dir):
        self.run = _integer(row, "run")
        self.seed = _integer(row, "seed")
        self.mean = _number(row, "mean")
        self.sd = _number(row, "sd")
        self.samples = _integer(row, "samples")
        self.failed = _integer(row, "failed")
        self.best_fitness = _number(row, "best_fitness")
        self.dir = _path(campaign_dir, row["run_dir"])
        self.seconds = _number(row, "seconds")
        self.evolved = _integer(row, "generations")
        # the run's effective config (flattened keys: "trial.steps"); without a config.yaml in
        # the run folder, the campaign.yaml's overrides (load_campaign fills them in)
        config = os.path.join(self.dir, "config.yaml")
        self.settings_path = config
        self.settings = read_yaml(config) if os.path.exists(config) else None

    def setting(self, key):
        """A number of the run's config ("evolution.population"), None when neither the run's
        config.yaml nor the campaign.yaml says it."""
        if self.settings is None or key not in self.settings:
            return None
        text = self.settings[key]
        try:
            return float(text)
        except ValueError:
            raise DataError("%s: %s '%s' is not a number" % (self.settings_path, key, text[:40]))

    def trial_seconds(self):
        """Trial length in seconds (trial.steps x trial.control_dt), None when unknown."""
        steps, dt = self.setting("trial.steps"), self.setting("trial.control_dt")
        return steps * dt if steps is not None and dt is not None else None

    def evaluation(self):
        """Rows of the run's evaluation.csv, numbers as floats."""
        return read_numeric_csv(os.path.join(self.dir, "evaluation.csv"), EVALUATION_HEADER)

    def generations(self):
        """Rows of the run's generations.csv, numbers as floats."""
        return read_numeric_csv(os.path.join(self.dir, "generations.csv"), GENERATIONS_HEADER)

    def other_evaluations(self):
        """The run's post-evaluations in other configs or under faults (`swarmsense evaluate
        RUN --config FILE` / `--faults FILE`): [OtherEvaluation], by file name."""
        try:
            names = sorted(os.listdir(self.dir))
        except OSError:
            return []
        return [OtherEvaluation(self.dir, name) for name in names
                if re.fullmatch(r"evaluation_.+\.csv", name)]


class OtherEvaluation:
    """RUN_DIR/evaluation_<stem>.csv and its _summary.yaml: `stem` names the config (and the
    faults) it ran in; `config` and `trial_steps` come from the summary ("" and None when
    the summary does not record them, as before they were written)."""

    def __init__(self, run_dir, name):
        self.name = name
        self.stem = name[len("evaluation_"):-len(".csv")]
        self.path = os.path.join(run_dir, name)
        summary = os.path.join(run_dir, name[:-len(".csv")] + "_summary.yaml")
        values = read_yaml(summary) if os.path.exists(summary) else {}
        self.config = values.get("config", "").strip('"')
        steps = values.get("trial_steps")
        try:
            self.trial_steps = float(steps) if steps is not None else None
        except ValueError:
            raise DataError("%s: trial_steps '%s' is not a number" % (summary, steps[:40]))
        self.rows = read_numeric_csv(self.path, EVALUATION_HEADER)


class Row(dict):
    """One CSV row (column -> text) that knows where it came from; a missing column is a
    DataError naming the file and line."""

    def __init__(self, values, where):
        super().__init__(values)
        self.where = where

    def __missing__(self, column):
        raise DataError("%s: no column '%s'" % (self.where, column))


def read_yaml(path):
    """The block-style YAML that swarmsense writes (config.yaml, campaign.yaml) as a flat dict
    of text: nested keys joined by dots ("evolution.population" -> "40"); flow values
    ("[5, 10, 20]") stay text, "{}" is an empty mapping. Anything else is a DataError."""
    values = {}
    stack = []  # (indent, key) of the mappings the current line is inside
    try:
        with open(path) as f:
            lines = f.read().splitlines()
    except OSError as error:
        raise DataError("%s: cannot read (%s)" % (path, error.strerror or error))
    except UnicodeDecodeError as error:
        raise DataError("%s: not a text file (%s)" % (path, error))
    for number, line in enumerate(lines, 1):
        text = re.sub(r"(^|\s)#.*$", "", line).rstrip()
        if not text.strip() or text.strip() == "{}":
            continue
        indent = len(text) - len(text.lstrip(" "))
        match = re.match(r"^([^:\s][^:]*):(?:\s+(.*))?$", text.strip())
        if not match:
            raise DataError("%s:%d: not a 'key: value' line" % (path, number))
        while stack and stack[-1][0] >= indent:
            stack.pop()
        key = ".".join([k for _, k in stack] + [match.group(1).strip()])
        value = (match.group(2) or "").strip()
        if not value:
            stack.append((indent, match.group(1).strip()))
        elif value.startswith("{") and value.endswith("}"):
            for item in filter(None, (i.strip() for i in value[1:-1].split(","))):
                inner, _, inner_value = item.partition(":")
                values[key + "." + inner.strip()] = inner_value.strip()
        else:
            values[key] = value
    return values


def read_threads(campaign_dir):
    """The --threads values of the campaign's commands as log.txt records them (sorted), or []
    when the log is gone or names none."""
    try:
        with open(os.path.join(campaign_dir, "log.txt"), errors="replace") as f:
            return sorted({int(t) for t in re.findall(r"--threads[ =](\d+)", f.read())})
    except OSError:
        return []


def _path(campaign_dir, relative):
    return os.path.join(campaign_dir, relative) if relative else ""


def _number(row, column):
    try:
        return float(row[column])
    except ValueError:
        raise DataError("%s: %s '%s' is not a number" % (row.where, column, row[column][:40]))


def _integer(row, column):
    try:
        return int(row[column])
    except ValueError:
        raise DataError("%s: %s '%s' is not an integer" % (row.where, column, row[column][:40]))


def _check_header(path, header, expected):
    first, last = expected
    if header[:len(first)] != first or (last and header[-len(last):] != last):
        raise DataError("%s:1: the header must be %s" %
                        (path, ",".join(first + ["..."] + last)))


def read_csv(path, expected_header=None):
    """Rows of a CSV file with a header (checked against expected_header: the columns it starts
    and ends with), as Rows of text; every row as wide as the header."""
    try:
        with open(path, newline="") as f:
            reader = csv.reader(f)
            header = next(reader, None)
            if not header:
                raise DataError("%s:1: empty (no header line)" % path)
            if expected_header:
                _check_header(path, header, expected_header)
            rows = []
            for fields in reader:
                where = "%s:%d" % (path, reader.line_num)
                if not fields:
                    continue
                if len(fields) != len(header):
                    raise DataError("%s: %d fields, the header has %d" %
                                    (where, len(fields), len(header)))
                rows.append(Row(zip(header, fields), where))
            return rows
    except OSError as error:
        raise DataError("%s: cannot read (%s)" % (path, error.strerror or error))
    except (csv.Error, UnicodeDecodeError) as error:
        raise DataError("%s: not a CSV file (%s)" % (path, error))


def read_numeric_csv(path, expected_header=None):
    """Rows of a CSV file of numbers, as Rows of floats."""
    rows = []
    for row in read_csv(path, expected_header):
        rows.append(Row({column: _number(row, column) for column in row}, row.where))
    return rows


def load_campaign_file(campaign_dir):
    """CAMPAIGN_DIR/campaign.yaml (the effective campaign) as a flat dict, {} without one."""
    path = os.path.join(campaign_dir, "campaign.yaml")
    return read_yaml(path) if os.path.exists(path) else {}


def load_campaign(campaign_dir):
    """The setups of a finished campaign, in campaign order, each with its runs; every file
    the report reads is read once here, so that damaged data stops it before any output."""
    setups_csv = os.path.join(campaign_dir, "setups.csv")
    runs_csv = os.path.join(campaign_dir, "runs.csv")
    campaign = load_campaign_file(campaign_dir)
    setups = [Setup(row, campaign_dir) for row in read_csv(setups_csv, SETUPS_HEADER)]
    if not setups:
        raise DataError("%s: holds no setups" % setups_csv)
    by_name = {s.name: s for s in setups}
    for row in read_csv(runs_csv, RUNS_HEADER):
        if row["setup"] not in by_name:
            raise DataError("%s: setup '%s' is not in %s" % (row.where, row["setup"][:40],
                                                             setups_csv))
        by_name[row["setup"]].runs.append(Run(row, campaign_dir))
    for s in setups:
        if not any(run.run == s.best_run for run in s.runs):
            raise DataError("%s: best_run %d of setup '%s' is not in %s" %
                            (s.where, s.best_run, s.name, runs_csv))
        for run in s.runs:
            run.evaluation()
            run.generations()
            run.other_evaluations()
            if run.settings is None and campaign:
                # the scale the campaign set on this setup (its config's own values are in the
                # source folder, not here)
                run.settings_path = os.path.join(campaign_dir, "campaign.yaml")
                run.settings = {}
                for prefix in ("overrides.", "setups.%s.overrides." % s.name):
                    run.settings.update({k[len(prefix):]: v for k, v in campaign.items()
                                         if k.startswith(prefix)})
        if s.trace and os.path.exists(s.trace):
            read_numeric_csv(s.trace, TRACE_HEADER)
        s.own_keys = own_override_keys(campaign, s.name)
    return setups


# override keys that set a campaign's scale; any other override makes a setup our own variant
SCALE_PREFIXES = ("evolution.", "trial.", "controller.")


def own_override_keys(campaign, setup_name):
    """The keys the campaign overrides on a setup (its own overrides and the campaign's) that
    are not scale keys, sorted: e.g. ["sensors.scanner.rays"]."""
    keys = set()
    for prefix in ("overrides.", "setups.%s.overrides." % setup_name):
        keys |= {k[len(prefix):] for k in campaign if k.startswith(prefix)}
    return sorted(k for k in keys if not k.startswith(SCALE_PREFIXES))
