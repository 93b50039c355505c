"""armando.snapshots against what the writers wrote: a short 2D run writes hdf5 snapshots
(one file per snapshot and one per run), CSV snapshots, a checkpoint and statistics.csv; the
module must read the same numbers from each (CSV and HDF5 both hold exact doubles), with the
step, time, dimension, units and materials, and order a folder's series by step.

usage: /usr/bin/python3 test_snapshots.py ARMANDO_EXE SOURCE_DIR SCRATCH_DIR"""
import os
import shutil
import subprocess
import sys
import unittest

EXE, SOURCE, SCRATCH = sys.argv[1:4]
sys.path.insert(0, os.path.join(SOURCE, "python"))
import numpy as np  # noqa: E402

from armando import snapshots  # noqa: E402

CASE = """name: box
dimension: 2
kernel: cubic_spline
density: continuity
time: {dt: 1.0e-4, steps: 6}
materials:
  gas: {eos: ideal_gas, gamma: 1.4, specific_heat: 718}
particles:
  - {shape: box, min: [0, 0], max: [0.1, 0.05], dx: 0.01, rho: 1.0, e: 2.5, h_factor: 1.3}
terms: [{type: pressure}]
output:
  statistics: {every: 2}
  writers:
    - {type: hdf5, every: 3}
    - {type: csv, every: 3, fields: [position, velocity, rho, p, e, m, h, id, temperature]}
"""


def run_case(out, extra=()):
    os.makedirs(SCRATCH, exist_ok=True)
    case = os.path.join(SCRATCH, "box.yaml")
    with open(case, "w") as fh:
        fh.write(CASE)
    subprocess.run([EXE, "run", case, "--output", out, "--quiet", "--overwrite", *extra],
                   check=True, env=dict(os.environ, OMP_NUM_THREADS="1"))


class Snapshots(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        shutil.rmtree(SCRATCH, ignore_errors=True)
        cls.out = os.path.join(SCRATCH, "out")
        run_case(cls.out)
        cls.run_file = os.path.join(SCRATCH, "one")
        run_case(cls.run_file, ["--set", "output.writers.0.per_snapshot=false"])

    def test_hdf5_snapshot_metadata(self):
        s = snapshots.load(os.path.join(self.out, "box_000003.h5"))
        self.assertEqual(s.step, 3)
        self.assertAlmostEqual(s.time, 3e-4, delta=1e-15)
        self.assertEqual(s.dim, 2)
        self.assertEqual(len(s), 50)
        self.assertEqual(s["position"].shape, (50, 2))
        self.assertEqual(s.units["p"], "Pa")
        self.assertEqual(s.units["temperature"], "K")
        self.assertEqual(s.materials, ["gas"])
        np.testing.assert_array_equal(s["x"], s["position"][:, 0])
        np.testing.assert_allclose(s["m"], 1.0 * 0.01 ** 2, rtol=1e-12)  # rho dx^2

    def test_csv_and_hdf5_hold_the_same_numbers(self):
        h = snapshots.load(os.path.join(self.out, "box_000006.h5"))
        c = snapshots.load(os.path.join(self.out, "box_000006.csv"))
        self.assertEqual(c.step, 6)
        self.assertEqual(c.dim, 2)
        order = np.argsort(c["id"])
        for name in ("position", "velocity", "rho", "p", "e", "m", "h", "temperature"):
            np.testing.assert_array_equal(c[name][order], h[name][np.argsort(h["id"])], name)

    def test_run_file_holds_every_snapshot(self):
        f = os.path.join(self.run_file, "box.h5")
        self.assertEqual(snapshots.steps(f), [0, 3, 6])
        one = snapshots.load(f, 3)
        sep = snapshots.load(os.path.join(self.out, "box_000003.h5"))
        np.testing.assert_array_equal(one["rho"], sep["rho"])
        with self.assertRaises(snapshots.SnapshotError) as e:
            snapshots.load(f, 4)
        self.assertIn("steps: 0, 3, 6", str(e.exception))

    def test_checkpoint_and_series(self):
        ck = snapshots.load(os.path.join(self.out, "checkpoint_000006.h5"))
        self.assertEqual(ck.step, 6)
        self.assertAlmostEqual(ck.time, 6e-4, delta=1e-15)
        last = snapshots.load(os.path.join(self.out, "box_000006.h5"))
        np.testing.assert_array_equal(ck["rho"][np.argsort(ck["id"])],
                                      last["rho"][np.argsort(last["id"])])
        steps = [s.step for s in snapshots.series(self.out)]
        self.assertEqual(steps, [0, 0, 3, 3, 6, 6])  # hdf5 and csv of each step, no checkpoint

    def test_statistics_table(self):
        t = snapshots.read_table(os.path.join(self.out, "statistics.csv"))
        np.testing.assert_array_equal(t["step"], [0, 2, 4, 6])
        s = snapshots.load(os.path.join(self.out, "box_000006.h5"))
        self.assertAlmostEqual(t["mass"][-1], s["m"].sum(), delta=1e-15)
        self.assertAlmostEqual(t["temperature_max"][-1], s["temperature"].max(), delta=1e-9)

    def test_field_names_match_across_formats_ignoring_case(self):
        # The csv reader lower-cases its header, hdf5 keeps the writer's names: a field is
        # found by either spelling in both (S_xx of a solid is s_xx in a csv file).
        h = snapshots.load(os.path.join(self.out, "box_000006.h5"))
        c = snapshots.load(os.path.join(self.out, "box_000006.csv"))
        h.fields["S_xx"] = h["p"]
        c.fields["s_xx"] = c["p"]
        for snap in (h, c):
            self.assertIn("S_xx", snap)
            self.assertIn("s_xx", snap)
            np.testing.assert_array_equal(snap["S_XX"], snap["p"])
        self.assertNotIn("s_yy", h)

    def test_missing_field_names_the_fields(self):
        s = snapshots.load(os.path.join(self.out, "box_000000.h5"))
        with self.assertRaises(snapshots.SnapshotError) as e:
            s["density"]
        self.assertIn("rho", str(e.exception))


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1], verbosity=2)
