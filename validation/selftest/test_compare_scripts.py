#!/usr/bin/python3
"""Self-test of the comparison scripts without the solver:
fake snapshots are made from the exact solutions (plus small noise) and from
deliberately wrong ones, and the exit codes are checked."""
import json
import os
import subprocess
import sys
import tempfile
import unittest

import numpy as np

VAL = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, VAL)
sys.path.insert(0, os.path.join(VAL, "riemann"))
sys.path.insert(0, os.path.join(VAL, "sedov"))
import exact_riemann  # noqa: E402
from common.snapshot import write_csv  # noqa: E402
from sedov_exact import SedovSolution  # noqa: E402

PY = sys.executable
LIU = ((1.0, 0.0, 1.0), (0.25, 0.0, 0.1795))


def book_positions():
    """Liu & Liu initial layout: 320 particles dx 0.001875 left, 80 dx 0.0075 right."""
    left = -0.6 + 0.001875 * np.arange(320)
    right = 0.0075 * (np.arange(80) + 1)
    return np.concatenate([left, right])


def fake_sod(path, shift=0.0, noise=0.0, seed=0):
    # equal-spaced particles (the layout is irrelevant for the comparison)
    x = np.linspace(-0.6, 0.6, 400)
    rho, u, p, e = exact_riemann.solve(LIU[0], LIU[1], 1.4, shift, 0.2, x)
    rng = np.random.default_rng(seed)
    rho = rho * (1.0 + noise * rng.standard_normal(len(x)))
    write_csv(path, {"x": x, "vx": u, "rho": rho, "p": p, "e": e, "c": np.sqrt(1.4 * p / rho),
                     "m": np.full(len(x), 0.001875), "h": np.full(len(x), 0.015),
                     "material": np.ones(len(x))})


def fake_sedov(path, E=1.0, t=0.1, noise=0.0, dx=0.0075, seed=0):
    s = SedovSolution(2, 1.4)
    g = np.arange(-0.5 + dx / 2, 0.5, dx)
    X, Y = np.meshgrid(g, g)
    x, y = X.ravel(), Y.ravel()
    r = np.hypot(x, y)
    rho, u, p, e = s.profiles(r, t, E, 1.0, p0=1e-5)
    rng = np.random.default_rng(seed)
    rho = rho * (1.0 + noise * rng.standard_normal(len(x)))
    rs = np.maximum(r, 1e-12)
    write_csv(path, {"x": x, "y": y, "vx": u * x / rs, "vy": u * y / rs, "rho": rho, "p": p, "e": e,
                     "c": np.zeros(len(x)), "m": np.full(len(x), dx * dx), "h": np.full(len(x), 1.3 * dx),
                     "material": np.ones(len(x))})


def load_json(path):
    with open(path) as fh:
        return json.load(fh)


def dump_json(doc, path):
    with open(path, "w") as fh:
        json.dump(doc, fh)


def run(*args):
    return subprocess.run([PY] + [str(a) for a in args], capture_output=True, text=True)


class CompareSod(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.d = self.tmp.name

    def tearDown(self):
        self.tmp.cleanup()

    def test_exact_with_noise_passes(self):
        csv = os.path.join(self.d, "sod_000040.csv")
        fake_sod(csv, noise=0.005)
        js = os.path.join(self.d, "m.json")
        png = os.path.join(self.d, "sod.png")
        pr = run(os.path.join(VAL, "sod", "compare_sod.py"), csv, "--t", "0.2", "--json", js, "--plot", png)
        self.assertEqual(pr.returncode, 0, pr.stdout + pr.stderr)
        doc = load_json(js)
        self.assertTrue(doc["pass"])
        self.assertLess(doc["metrics"]["mean_abs_rho_error"], 5e-3)
        self.assertLess(doc["metrics"]["mean_abs_u_error"], 1e-6)
        self.assertTrue(os.path.getsize(png) > 1000)
        self.assertEqual(doc["plots"], ["sod.png"])

    def test_shifted_solution_fails(self):
        csv = os.path.join(self.d, "shifted.csv")
        fake_sod(csv, shift=0.05)
        pr = run(os.path.join(VAL, "sod", "compare_sod.py"), csv, "--t", "0.2")
        self.assertEqual(pr.returncode, 1, pr.stdout + pr.stderr)
        self.assertIn("FAIL", pr.stdout)

    def test_threshold_option(self):
        csv = os.path.join(self.d, "noisy.csv")
        fake_sod(csv, noise=0.02)
        ok = run(os.path.join(VAL, "sod", "compare_sod.py"), csv, "--max-mean-rho-error", "0.05")
        bad = run(os.path.join(VAL, "sod", "compare_sod.py"), csv, "--max-mean-rho-error", "1e-4")
        self.assertEqual((ok.returncode, bad.returncode), (0, 1))

    def test_bad_input(self):
        pr = run(os.path.join(VAL, "sod", "compare_sod.py"), os.path.join(self.d, "missing.csv"))
        self.assertEqual(pr.returncode, 2)
        bad = os.path.join(self.d, "bad.csv")
        with open(bad, "w") as fh:
            fh.write("x,vx\n0,0\n")
        pr = run(os.path.join(VAL, "sod", "compare_sod.py"), bad)
        self.assertEqual(pr.returncode, 2)
        self.assertIn("rho", pr.stderr)

    def test_book_layout_exact(self):
        # exact values at the book's particle positions give (numerically) zero error
        x = book_positions()
        rho, u, p, e = exact_riemann.solve(LIU[0], LIU[1], 1.4, 0.0, 0.2, x)
        csv = os.path.join(self.d, "book.csv")
        write_csv(csv, {"x": x, "vx": u, "rho": rho, "p": p, "e": e})
        js = os.path.join(self.d, "book.json")
        pr = run(os.path.join(VAL, "sod", "compare_sod.py"), csv, "--json", js)
        self.assertEqual(pr.returncode, 0, pr.stdout + pr.stderr)
        self.assertLess(load_json(js)["metrics"]["max_abs_rho_error"], 1e-8)


class CompareSedov(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.d = self.tmp.name

    def tearDown(self):
        self.tmp.cleanup()

    def test_exact_passes_wrong_energy_fails(self):
        csv = os.path.join(self.d, "sedov.csv")
        fake_sedov(csv, noise=0.01)
        js = os.path.join(self.d, "s.json")
        script = os.path.join(VAL, "sedov", "compare_sedov.py")
        common = ["--t", "0.1", "--rho0", "1", "--gamma", "1.4", "--dim", "2", "--nbins", "60"]
        pr = run(script, csv, "--E", "1.0", "--json", js, *common)
        self.assertEqual(pr.returncode, 0, pr.stdout + pr.stderr)
        m = load_json(js)["metrics"]
        self.assertLess(m["shock_radius_rel_error"], 0.03)
        self.assertLess(m["mean_density_profile_error"], 0.01)
        # analysing with E / 2 predicts R smaller by 2^(1/4): ~16 % off
        pr = run(script, csv, "--E", "0.5", *common)
        self.assertEqual(pr.returncode, 1, pr.stdout + pr.stderr)
        # the half-maximum estimator is sharper on unsmoothed data
        pr = run(script, csv, "--E", "1.0", "--json", js, "--shock-estimator", "halfmax", *common)
        self.assertEqual(pr.returncode, 0)
        self.assertLess(load_json(js)["metrics"]["shock_radius_rel_error"], 0.01)

    def test_centre_option(self):
        csv = os.path.join(self.d, "sedov.csv")
        fake_sedov(csv)
        script = os.path.join(VAL, "sedov", "compare_sedov.py")
        common = ["--t", "0.1", "--E", "1", "--rho0", "1", "--dim", "2", "--nbins", "60"]
        self.assertEqual(run(script, csv, "--centre", "0", "0", *common).returncode, 0)
        self.assertEqual(run(script, csv, "--centre", "0.05", "0", *common).returncode, 1)


def fake_cavity(path, lid_scale=1.0, dx=0.025):
    """Ghia's profiles, piecewise linear, on a lattice: u(y) everywhere, v(x) everywhere."""
    rows = {"u": [], "v": []}
    with open(os.path.join(VAL, "cavity", "ghia_1982_re100.csv")) as fh:
        for line in fh:
            f = line.strip().split(",")
            if line.startswith("#") or f[0] not in rows:
                continue
            rows[f[0]].append((float(f[1]), float(f[2])))
    gu, gv = sorted(rows["u"]), sorted(rows["v"])
    c = np.arange(dx / 2, 1.0, dx)
    X, Y = np.meshgrid(c, c)
    x, y = X.ravel(), Y.ravel()
    u = lid_scale * np.interp(y, [p[0] for p in gu], [p[1] for p in gu])
    v = np.interp(x, [p[0] for p in gv], [p[1] for p in gv])
    write_csv(path, {"x": x, "y": y, "vx": u, "vy": v, "kind": np.zeros(len(x))})


class CompareCavity(unittest.TestCase):
    def run_compare(self, lid_scale):
        with tempfile.TemporaryDirectory() as d:
            snap = os.path.join(d, "cavity.csv")
            fake_cavity(snap, lid_scale)
            out = os.path.join(d, "m.json")
            rc = subprocess.run([PY, os.path.join(VAL, "cavity", "compare_cavity.py"), snap,
                                 "--dx", "0.025", "--tol", "0.05", "--json", out],
                                capture_output=True, text=True).returncode
            return rc, load_json(out)["metrics"]["max_abs_velocity_error"]

    def test_ghia_profile_passes(self):
        # The local plane reads Ghia's own profile to the kinks of its sampling (0.017 U); a
        # plain mean over the disc that the lid cuts read it 0.073 U off.
        rc, err = self.run_compare(1.0)
        self.assertEqual(rc, 0)
        self.assertLess(err, 0.02)

    def test_lagging_lid_fails(self):
        rc, err = self.run_compare(0.9)  # u 10 % low everywhere: 0.084 U under the lid
        self.assertEqual(rc, 1)
        self.assertGreater(err, 0.05)


class ProbePressure(unittest.TestCase):
    """The noise measure: a column's ringing (amplitude 3500 Pa, period 0.053 s) plus white
    noise of rms 20 Pa, sampled every 4e-4 s, reads 20 Pa; the ringing alone about 1 Pa."""

    def noise(self, sigma):
        with tempfile.TemporaryDirectory() as d:
            t = np.arange(0, 0.4, 4e-4)
            rng = np.random.default_rng(3)
            p = 3826 - 3500 * np.cos(2 * np.pi * t / 0.053) + sigma * rng.standard_normal(len(t))
            with open(os.path.join(d, "probe_floor.csv"), "w") as fh:
                fh.write("step,time,point,x,y,z,weight,rho,p,vx,vy,vz,e,temperature\n")
                for k in range(len(t)):
                    fh.write(f"{5 * k},{t[k]},0,0.1,0.01,0,1,1000,{p[k]},0,0,0,0,nan\n")
            out = subprocess.run([PY, os.path.join(VAL, "dam_break", "probe_pressure.py"),
                                  f"run={d}", "--p-ref", "3826", "--from", "0.1", "--to", "0.4"],
                                 capture_output=True, text=True, check=True).stdout
            return float(out.split("noise (rms high-pass)")[1].split("Pa")[0])

    def test_white_noise_is_measured(self):
        # The quadratic fit over 25 samples absorbs 3/25 of the variance: sqrt(0.88) sigma.
        self.assertAlmostEqual(self.noise(20.0), 20.0 * 0.94, delta=2.0)

    def test_ringing_is_not_noise(self):
        # What the fit leaves of the ringing: 1.1 Pa (0.03 % of p_ref), under the 5.4 Pa the
        # quietest measured run shows (docs/kernels-and-density.md).
        self.assertLess(self.noise(0.0), 2.0)


if __name__ == "__main__":
    unittest.main(verbosity=2)
