"""Reading armando CSV snapshots (one header row, then one row per real particle).

Columns are found by name, so any order and any subset of x, y, z, vx, vy, vz, rho, p,
e, c, m, h, material works; a leading '#' on the header and spaces around names are
tolerated.  Non-numeric cells (e.g. a material name) become NaN in that column."""
import csv
import math

import numpy as np


class SnapshotError(RuntimeError):
    pass


def read_csv(path):
    """Return {column name: numpy float array}."""
    try:
        fh = open(path, newline="")
    except OSError as exc:
        raise SnapshotError("cannot open %s: %s" % (path, exc.strerror))
    with fh:
        rows = [r for r in csv.reader(fh) if r and any(c.strip() for c in r)]
    if not rows:
        raise SnapshotError("%s is empty" % path)
    names = [c.strip().lstrip("#").strip().lower() for c in rows[0]]
    data = {n: [] for n in names}
    for lineno, row in enumerate(rows[1:], start=2):
        if len(row) != len(names):
            raise SnapshotError("%s:%d: %d columns, header has %d" % (path, lineno, len(row), len(names)))
        for n, cell in zip(names, row):
            try:
                data[n].append(float(cell))
            except ValueError:
                data[n].append(math.nan)
    if len(rows) < 2:
        raise SnapshotError("%s has a header but no particles" % path)
    return {n: np.asarray(v, dtype=float) for n, v in data.items()}


def require(snap, path, *cols):
    missing = [c for c in cols if c not in snap]
    if missing:
        raise SnapshotError("%s lacks column(s) %s; has %s" % (path, ", ".join(missing), ", ".join(snap)))


def write_csv(path, columns, exact=False):
    """Write {name: array} in armando's layout (used by the self-tests); exact: every
    double to the last bit (as armando writes them), for tests of round-off bounds."""
    names = list(columns)
    n = len(columns[names[0]])
    fmt = "%.17g" if exact else "%.10g"
    with open(path, "w", newline="") as fh:
        fh.write(",".join(names) + "\n")
        for i in range(n):
            fh.write(",".join(fmt % columns[k][i] for k in names) + "\n")
