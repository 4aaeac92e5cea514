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
