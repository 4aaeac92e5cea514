"""Table cells for people (markdown, HTML): mean and sd columns merged into "m ± sd", and a
value beside the thesis' into "ours / thesis"."""


def short(value):
    """A number with 4 significant digits; anything else as text."""
    if isinstance(value, float):
        return "%.4g" % value
    return str(value)


def display_columns(columns, labels=None):
    """[(label, cell function of a row)]: each "<x>_mean" followed by "<x>_sd" becomes one
    column "<x> mean ± sd"; each "<x>" followed by "thesis_<x>" one column "<x> (ours /
    thesis)"; every other column stays as it is. `labels` renames a column (by its first
    name) in the header."""
    labels = labels or {}
    shown = []
    i = 0
    while i < len(columns):
        name = columns[i]
        following = columns[i + 1] if i + 1 < len(columns) else None
        if name.endswith("_mean") and following == name[:-5] + "_sd":
            shown.append((labels.get(name, name[:-5] + " mean ± sd"), _pair(name, following)))
            i += 2
            continue
        if following == "thesis_" + name:
            shown.append((labels.get(name, name + " (ours / thesis)"),
                          _beside(name, following)))
            i += 2
            continue
        shown.append((labels.get(name, name), lambda row, key=name: short(row[key])))
        i += 1
    return shown


def _pair(mean_key, sd_key):
    def cell(row):
        if row[mean_key] == "":
            return ""
        if row[sd_key] == "":  # a value reported without its sd
            return short(row[mean_key])
        return "%s ± %s" % (short(row[mean_key]), short(row[sd_key]))
    return cell


def _beside(ours_key, thesis_key):
    def cell(row):
        thesis = row[thesis_key]
        return "%s / %s" % (short(row[ours_key]), short(thesis) if thesis != "" else "-")
    return cell
