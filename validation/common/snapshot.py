"""Reading armando CSV snapshots for the validation scripts: a thin wrapper over the
project's own module armando.snapshots (python/armando/snapshots.py), kept so the scripts'
imports stay as they are. Columns are found by name, so any order and any subset of x, y, z,
vx, vy, vz, rho, p, e, c, m, h, material works; a leading '#' on the header and spaces around
names are tolerated.  Non-numeric cells (e.g. a material name) become NaN in that column."""
import os
import sys

# The module beside this code first: python/ in the source tree, or, for an installed suite
# (PREFIX/share/armando/validation/common), PREFIX/lib/python3/site-packages.
_HERE = os.path.dirname(os.path.abspath(__file__))
for _python in (os.path.join(_HERE, "..", "..", "python"),
                os.path.join(_HERE, "..", "..", "..", "..", "lib", "python3", "site-packages")):
    if os.path.isfile(os.path.join(_python, "armando", "snapshots.py")):
        if _python not in sys.path:
            sys.path.insert(0, _python)
        break

from armando.snapshots import SnapshotError, load, read_csv, require, series, write_csv  # noqa: E402,F401
