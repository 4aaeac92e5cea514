"""Files written whole or not at all: through a temporary file beside them, then renamed."""

import os


def write_atomically(path, text):
    """Writes text to path through a temporary file beside it."""
    tmp = path + ".tmp"
    with open(tmp, "w", newline="") as f:
        f.write(text)
        f.flush()
        os.fsync(f.fileno())
    os.replace(tmp, path)


def save_figure(fig, prefix):
    """Writes PREFIX.png and PREFIX.svg through temporary files (no dates inside, so re-runs
    give the same files); returns their paths."""
    paths = []
    for ext in ("png", "svg"):
        path = prefix + "." + ext
        tmp = path + ".tmp." + ext
        fig.savefig(tmp, dpi=110, bbox_inches="tight",
                    metadata={"Date": None} if ext == "svg" else {"Software": None})
        os.replace(tmp, path)
        paths.append(path)
    return paths
