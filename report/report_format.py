"""Table cells for people (markdown, HTML): mean and sd columns merged into "m ± sd"."""


def short(value):
    """A number with 4 significant digits; anything else as text."""
    if isinstance(value, float):
        return "%.4g" % value
    return str(value)


def display_columns(columns):
    """[(label, cell function of a row)]: each "<x>_mean" followed by "<x>_sd" becomes one
    column "<x> mean ± sd"; every other column stays as it is."""
    shown = []
    i = 0
    while i < len(columns):
        name = columns[i]
        if name.endswith("_mean") and i + 1 < len(columns) and columns[i + 1] == name[:-5] + "_sd":
            shown.append((name[:-5] + " mean ± sd", _pair(name, columns[i + 1])))
            i += 2
            continue
        shown.append((name, lambda row, key=name: short(row[key])))
        i += 1
    return shown


def _pair(mean_key, sd_key):
    def cell(row):
        if row[mean_key] == "":
            return ""
        return "%s ± %s" % (short(row[mean_key]), short(row[sd_key]))
    return cell
