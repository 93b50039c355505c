"""Reading armando CSV snapshots for the validation scripts: a thin wrapper over the
project's own module armando.snapshots (python/armando/snapshots.py), kept so the scripts'
imports stay as they are. Columns are found by name, so any order and any subset of x, y, z,
vx, vy, vz, rho, p, e, c, m, h, material works; a leading '#' on the header and spaces around
names are tolerated.  Non-numeric cells (e.g. a material name) become NaN in that column."""
import os
import sys

# The source tree's module first, so validation reads files with the code beside it.
_PYTHON = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python")
if os.path.isdir(_PYTHON) and _PYTHON not in sys.path:
    sys.path.insert(0, _PYTHON)

from armando.snapshots import SnapshotError, load, read_csv, require, series, write_csv  # noqa: E402,F401
