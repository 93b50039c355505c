"""Reading armando's output files into numpy arrays.

    from armando import snapshots
    s = snapshots.load("out/sod/sod_000200.h5")       # an hdf5-writer snapshot (last step)
    s["rho"], s["position"], s.time, s.step, s.dim, s.units["p"]
    for s in snapshots.series("out/sod"): ...         # every snapshot of a folder, by step
    stats = snapshots.read_table("out/sod/statistics.csv")   # statistics / probe files

Files: hdf5-writer snapshots (/snapshots/<step>, one or many per file), particle files and
checkpoints (/particles; a checkpoint's step and time from /checkpoint), and csv-writer
snapshots (<case>_<step>.csv: no time, no units). Vector fields (position, velocity) are
N x dim arrays; a CSV's x, y, z / vx, vy, vz columns are offered under both names.

Needs numpy; h5py for HDF5 files (Debian: python3-numpy, python3-h5py, seen by /usr/bin/python3).
"""
import csv
import math
import os
import re

import numpy as np

__all__ = ["SnapshotError", "Snapshot", "load", "steps", "series", "read_csv", "read_table",
           "require", "write_csv"]


class SnapshotError(RuntimeError):
    pass


class Snapshot:
    """One snapshot: fields by name (numpy arrays over the real particles) and metadata."""

    def __init__(self, path, fields, step=0, time=math.nan, dim=None, units=None, materials=None):
        self.path = str(path)
        self.fields = fields
        self.step = int(step)
        self.time = float(time)
        self.dim = dim if dim is not None else _dim_of(fields)
        self.units = units or {}
        self.materials = list(materials or [])

    def _key(self, name):
        """`name`, or the one field that matches it ignoring case (a csv snapshot's names are
        lower-cased, an hdf5 one keeps the writer's: S_xx is s_xx in both), or None."""
        if name in self.fields:
            return name
        match = [k for k in self.fields if k.lower() == name.lower()]
        return match[0] if len(match) == 1 else None

    def __getitem__(self, name):
        key = self._key(name)
        if key is None:
            raise SnapshotError("%s (step %d) has no field '%s'; fields: %s"
                                % (self.path, self.step, name, ", ".join(sorted(self.fields))))
        return self.fields[key]

    def __contains__(self, name):
        return self._key(name) is not None

    def names(self):
        return sorted(self.fields)

    def __len__(self):
        return len(next(iter(self.fields.values()))) if self.fields else 0

    def __repr__(self):
        return "Snapshot(%r, step=%d, time=%g, dim=%s, %d particles)" % (
            self.path, self.step, self.time, self.dim, len(self))


def _dim_of(fields):
    if "position" in fields and fields["position"].ndim == 2:
        return fields["position"].shape[1]
    return sum(1 for a in "xyz" if a in fields) or None


def _h5py():
    try:
        import h5py
    except ImportError as exc:  # pragma: no cover - depends on the machine
        raise SnapshotError("reading HDF5 needs h5py (Debian: apt-get install python3-h5py): %s"
                            % exc)
    return h5py


def _text(v):
    return v.decode() if isinstance(v, bytes) else str(v)


def _read_group(path, g, dim):
    fields, units = {}, {}
    n = int(g.attrs.get("n_real", g.attrs.get("count", 0)))
    for name, d in g.items():
        if name == "extra":
            for xname, xd in d.items():
                fields[xname] = np.asarray(xd[...])[:n]
                units[xname] = _text(xd.attrs.get("unit", ""))
            continue
        a = np.asarray(d[...])[:n]
        if name in ("position", "velocity") and a.ndim == 2:
            a = a[:, :dim]
        fields[name] = a
        units[name] = _text(d.attrs.get("unit", ""))
    for name, cols in (("position", "xyz"), ("velocity", ("vx", "vy", "vz"))):
        if name in fields:
            for k in range(dim):
                fields.setdefault(cols[k], fields[name][:, k])
                units.setdefault(cols[k], units[name])
    mats = [_text(m) for m in g.attrs.get("material_names", [])]
    return fields, units, mats


def steps(path):
    """Steps held by an hdf5-writer file, ascending ([] for a particle file or checkpoint)."""
    h5py = _h5py()
    with h5py.File(path, "r") as f:
        if "snapshots" not in f:
            return []
        return sorted(int(f["snapshots"][k].attrs["step"]) for k in f["snapshots"])


def load(path, step=None):
    """The snapshot in `path` (an .h5 or .csv file); for an hdf5-writer file, the snapshot
    of `step` (default: the last one)."""
    path = str(path)
    if path.endswith(".csv"):
        fields = read_csv(path)
        dim = _dim_of(fields)
        if dim:
            fields["position"] = np.column_stack([fields[a] for a in "xyz"[:dim]])
            if all(("v" + a) in fields for a in "xyz"[:dim]):
                fields["velocity"] = np.column_stack([fields["v" + a] for a in "xyz"[:dim]])
        m = re.search(r"_(\d+)\.csv$", path)
        return Snapshot(path, fields, step=int(m.group(1)) if m else 0, dim=dim)
    h5py = _h5py()
    try:
        f = h5py.File(path, "r")
    except OSError as exc:
        raise SnapshotError("cannot open %s: %s" % (path, exc))
    with f:
        if "snapshots" in f:
            groups = {int(g.attrs["step"]): g for g in f["snapshots"].values()}
            if not groups:
                raise SnapshotError("%s holds no snapshot" % path)
            s = max(groups) if step is None else int(step)
            if s not in groups:
                raise SnapshotError("%s has no snapshot of step %d; steps: %s"
                                    % (path, s, ", ".join(map(str, sorted(groups)))))
            g = groups[s]
            dim = int(g.attrs.get("dim", 3))
            fields, units, mats = _read_group(path, g, dim)
            return Snapshot(path, fields, s, float(g.attrs["time"]), dim, units, mats)
        if "particles" in f:
            g = f["particles"]
            dim = int(g.attrs.get("dim", 3))
            fields, units, mats = _read_group(path, g, dim)
            st, t = 0, math.nan
            if "checkpoint" in f:
                st = int(f["checkpoint"].attrs["step"])
                t = float(f["checkpoint"].attrs["time"])
            return Snapshot(path, fields, st, t, dim, units, mats)
    raise SnapshotError("%s is neither an armando snapshot, particle file nor checkpoint" % path)


def series(*paths):
    """Every snapshot of the given files and folders (folders: their hdf5 and csv
    snapshots, not checkpoints or statistics), ordered by step."""
    files = []
    for p in paths:
        p = str(p)
        if os.path.isdir(p):
            for n in sorted(os.listdir(p)):
                if n.startswith((".", "checkpoint_", "postmortem_")):
                    continue
                if n.endswith(".h5") or re.search(r"_\d+\.csv$", n):
                    files.append(os.path.join(p, n))
        else:
            files.append(p)
    out = []
    for f in files:
        if f.endswith(".h5"):
            held = steps(f)
            out += [load(f, s) for s in held] if held else [load(f)]
        else:
            out.append(load(f))
    out.sort(key=lambda s: s.step)
    return out


def read_csv(path):
    """Return {column name: numpy float array} of a CSV with one header row (snapshots,
    statistics.csv, probe files). Columns are found by name, any order and subset; a leading
    '#' on the header and spaces around names are tolerated, names are lower-cased, and
    non-numeric cells become NaN."""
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
            raise SnapshotError("%s:%d: %d columns, header has %d"
                                % (path, lineno, len(row), len(names)))
        for n, cell in zip(names, row):
            try:
                data[n].append(float(cell))
            except ValueError:
                data[n].append(math.nan)
    if len(rows) < 2:
        raise SnapshotError("%s has a header but no rows" % path)
    return {n: np.asarray(v, dtype=float) for n, v in data.items()}


read_table = read_csv


def require(snap, path, *cols):
    """SnapshotError naming the missing columns of `snap` (a dict or Snapshot)."""
    have = snap.names() if isinstance(snap, Snapshot) else list(snap)
    missing = [c for c in cols if c not in snap]
    if missing:
        raise SnapshotError("%s lacks column(s) %s; has %s"
                            % (path, ", ".join(missing), ", ".join(have)))


def write_csv(path, columns, exact=False):
    """Write {name: array} in the csv writer's layout (test inputs); exact: every double to
    the last bit (as armando writes them), for tests of round-off bounds."""
    names = list(columns)
    n = len(columns[names[0]])
    fmt = "%.17g" if exact else "%.10g"
    with open(path, "w", newline="") as fh:
        fh.write(",".join(names) + "\n")
        for i in range(n):
            fh.write(",".join(fmt % columns[k][i] for k in names) + "\n")
