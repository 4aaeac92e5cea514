"""A CSV file read strictly for the report's figure scripts: the exact header, the same number
of fields on every line, and an InputProblem naming the file (and line) otherwise."""

import csv


class InputProblem(Exception):
    pass


def read_checked_rows(path, columns, what):
    """(line number, {column: text}) of every data line of `path`, whose header must be
    `columns`; `what` names the kind of file in the message ("a transfer card")."""
    try:
        with open(path, newline="") as f:
            rows = list(csv.reader(f))
    except OSError as e:
        raise InputProblem("%s: cannot read: %s" % (path, e.strerror))
    if not rows or rows[0] != columns:
        raise InputProblem("%s: not %s (header must be %s)" % (path, what, ",".join(columns)))
    out = []
    for line, row in enumerate(rows[1:], start=2):
        if len(row) != len(columns):
            raise InputProblem("%s:%d: %d columns, expected %d" % (path, line, len(row), len(columns)))
        out.append((line, dict(zip(columns, row))))
    return out
