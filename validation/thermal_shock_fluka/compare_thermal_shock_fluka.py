#!/usr/bin/python3
"""Thermal shock in a laterally confined column heated by a FLUKA binning.

A slab |x - x0| < a of a column at rest is heated uniformly and faster than it can expand
(deposition time << a / c0). At constant density the Mie-Grueneisen pressure rises by
p0 = Gamma0 rho0 de. Linear acoustics then splits that step into two waves of amplitude
p0 / 2 moving out at the sound speed c0: p(x, t) = p0/2 [H(a - |x - x0 - c0 t|) +
H(a - |x - x0 + c0 t|)].

Checks (each within --tolerance, default 5 %):
  early snapshot: mean pressure in the still-compressed core / p0 - 1
  late snapshot (t > a / c0, the waves have left the slab): plateau pressure of each wave
  (mean over the middle half of its exact extent) / (p0 / 2) - 1, and the speed of each
  wave, from its pressure-weighted centroid, / c0 - 1.

Exit status: 0 pass, 1 a check fails, 2 the input cannot be read."""
import argparse
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(HERE))
from common import metrics as mx  # noqa: E402
from common.snapshot import SnapshotError, read_csv, require  # noqa: E402


def parse_args(argv):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("early", help="CSV snapshot shortly after the deposition")
    ap.add_argument("late", help="CSV snapshot after the waves have left the slab")
    ap.add_argument("--t-early", type=float, required=True)
    ap.add_argument("--t-late", type=float, required=True)
    ap.add_argument("--t-deposit", type=float, default=0.0,
                    help="deposition time; the waves start at its middle")
    ap.add_argument("--gamma0", type=float, default=1.96)
    ap.add_argument("--rho0", type=float, default=13540.0)
    ap.add_argument("--c0", type=float, default=1490.0)
    ap.add_argument("--de", type=float, required=True, help="specific energy deposited [J/kg]")
    ap.add_argument("--x0", type=float, default=0.0, help="centre of the heated slab [m]")
    ap.add_argument("--a", type=float, required=True, help="half width of the heated slab [m]")
    ap.add_argument("--h", type=float, default=0.0, help="smoothing length (fronts are spread over ~2h)")
    ap.add_argument("--tolerance", type=float, default=0.05)
    ap.add_argument("--plot")
    ap.add_argument("--json")
    ap.add_argument("--case", default="thermal_shock")
    return ap.parse_args(argv)


def main(argv):
    args = parse_args(argv)
    try:
        early = read_csv(args.early)
        late = read_csv(args.late)
        require(early, args.early, "x", "p")
        require(late, args.late, "x", "p")
    except SnapshotError as exc:
        print("compare_thermal_shock: %s" % exc, file=sys.stderr)
        return 2
    p0 = args.gamma0 * args.rho0 * args.de
    a, c0, x0 = args.a, args.c0, args.x0
    te = args.t_early - 0.5 * args.t_deposit
    tl = args.t_late - 0.5 * args.t_deposit
    # Early: the core not yet reached by the relief from the slab's edges (and 2h from it).
    xe, pe = early["x"] - x0, early["p"]
    core = np.abs(xe) < a - c0 * te - 2 * args.h
    core_ratio = float(np.mean(pe[core]) / p0) if core.any() else float("nan")
    # Late: each wave's plateau and centroid.
    xl, pl = late["x"] - x0, late["p"]
    metrics = {"p0": p0, "core_pressure_ratio": core_ratio, "core_particles": int(core.sum())}
    checks = [mx.check("core_pressure_error", abs(core_ratio - 1), args.tolerance)]
    for side, sign in (("right", 1.0), ("left", -1.0)):
        centre = sign * c0 * tl
        plateau = np.abs(xl - centre) < 0.5 * a
        amp = float(np.mean(pl[plateau]) / (0.5 * p0)) if plateau.any() else float("nan")
        half = (sign * xl > 0)
        w = np.clip(pl[half], 0.0, None)
        centroid = float(np.sum(w * xl[half]) / np.sum(w)) if w.sum() > 0 else float("nan")
        speed = abs(centroid) / tl
        metrics["%s_amplitude_ratio" % side] = amp
        metrics["%s_speed" % side] = speed
        checks.append(mx.check("%s_amplitude_error" % side, abs(amp - 1), args.tolerance))
        checks.append(mx.check("%s_speed_error" % side, abs(speed / c0 - 1), args.tolerance))
    plots = []
    if args.plot:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(2, 1, figsize=(8, 7), sharex=True)
        for k, (snap_x, snap_p, t, label) in enumerate(
                ((xe, pe, te, "t = %.3g s" % args.t_early), (xl, pl, tl, "t = %.3g s" % args.t_late))):
            xs = np.linspace(snap_x.min(), snap_x.max(), 4000)
            exact = 0.5 * p0 * ((np.abs(xs - c0 * t) < a).astype(float) +
                                (np.abs(xs + c0 * t) < a).astype(float))
            order = np.argsort(snap_x)
            ax[k].plot(1e2 * snap_x[order], snap_p[order] / 1e6, ".", ms=2, label="armando (SPH)")
            ax[k].plot(1e2 * xs, exact / 1e6, "-", lw=1, label="linear acoustics")
            ax[k].set_ylabel("p [MPa]")
            ax[k].set_title(label)
            ax[k].legend(loc="upper right")
        ax[1].set_xlabel("x - x0 [cm]")
        fig.suptitle("Thermal shock from a FLUKA binning: p0 = Gamma0 rho0 de = %.4g Pa" % p0)
        fig.tight_layout()
        fig.savefig(args.plot, dpi=110)
        plots.append(args.plot)
    params = {"p0": p0, "a": a, "c0": c0, "t_early": args.t_early, "t_late": args.t_late,
              "tolerance": args.tolerance}
    doc = {"pass": all(c["pass"] for c in checks)}
    if args.json:
        doc = mx.write(args.json, args.case, os.path.basename(__file__), args.late, params,
                       metrics, checks, plots)
    for c in checks:
        print("%-24s %.4g (tolerance %.3g) %s" % (c["metric"], c["value"], c["tolerance"],
                                                   "ok" if c["pass"] else "FAIL"))
    for k, v in metrics.items():
        print("%-24s %s" % (k, v))
    return 0 if doc["pass"] else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
