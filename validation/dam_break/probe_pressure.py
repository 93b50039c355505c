#!/usr/bin/env python3
"""Wall-probe pressure of the 2D dam break with and without density diffusion.

Reads the point probe `probe_<name>.csv` (docs/diagnostics.md) of several runs, given as
LABEL=DIR, and for each prints, over t_from <= t <= t_to:
  mean    the mean pressure,
  rel     (mean - p_ref) / p_ref, when --p-ref is given (the hydrostatic value at rest),
  noise   the rms of the high-pass part: p minus its local quadratic fit over --window
          seconds, which keeps the slow change (the flow, the column's acoustic ringing) and
          measures the sample-to-sample noise.
Plots p(t) of every run (and p_ref) to --png. Exit 0; 2 on bad input.

  /usr/bin/python3 validation/dam_break/probe_pressure.py \
      "no diffusion=out/rest_none" "fourtakas=out/rest_fourtakas" --probe floor \
      --p-ref 3826 --from 0.1 --to 0.4 --png rest.png
"""
import argparse
import csv
import math
import os
import sys


def read_probe(path):
    t, p = [], []
    with open(path) as fh:
        r = csv.reader(fh)
        head = next(r)
        it, ip = head.index("time"), head.index("p")
        for row in r:
            t.append(float(row[it]))
            p.append(float(row[ip]))
    return t, p


def smooth_part(t, p, window):
    """At each sample, the local quadratic least-squares fit over +-window/2: the slow part
    (a running mean would leave the curvature of the column's acoustic ringing in the
    residue: 1 % of its amplitude for a window of 1/13 of its period)."""
    import numpy as np
    t, p = np.asarray(t), np.asarray(p)
    out = np.empty_like(p)
    for k in range(len(t)):
        sel = np.abs(t - t[k]) <= 0.5 * window
        if sel.sum() < 4:
            out[k] = p[k]
            continue
        c = np.polyfit(t[sel] - t[k], p[sel], 2)
        out[k] = c[-1]
    return out


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("runs", nargs="+", help="LABEL=DIR")
    ap.add_argument("--probe", default="floor")
    ap.add_argument("--p-ref", type=float, help="hydrostatic pressure at the probe [Pa]")
    ap.add_argument("--from", dest="t0", type=float, default=0.0)
    ap.add_argument("--to", dest="t1", type=float, default=math.inf)
    ap.add_argument("--window", type=float, default=0.01, help="local fit window [s]")
    ap.add_argument("--title", default="")
    ap.add_argument("--png")
    a = ap.parse_args()
    series = []
    for run in a.runs:
        if "=" not in run:
            print(f"error: run '{run}' is not LABEL=DIR", file=sys.stderr)
            return 2
        label, d = run.split("=", 1)
        path = os.path.join(d, f"probe_{a.probe}.csv")
        if not os.path.isfile(path):
            print(f"error: {path}: no such probe file", file=sys.stderr)
            return 2
        t, p = read_probe(path)
        smooth = smooth_part(t, p, a.window)
        sel = [k for k, tk in enumerate(t) if a.t0 <= tk <= a.t1 and math.isfinite(p[k])]
        if not sel:
            print(f"error: {path}: no samples in [{a.t0}, {a.t1}]", file=sys.stderr)
            return 2
        mean = sum(p[k] for k in sel) / len(sel)
        noise = math.sqrt(sum((p[k] - smooth[k]) ** 2 for k in sel) / len(sel))
        line = f"{label}: mean {mean:.1f} Pa, noise (rms high-pass) {noise:.1f} Pa"
        if a.p_ref:
            line += f" = {100 * noise / a.p_ref:.2f} % of p_ref; mean - p_ref {100 * (mean / a.p_ref - 1):+.2f} %"
        print(line)
        series.append((label, t, p))
    if a.png:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(7, 4))
        for label, t, p in series:
            ax.plot(t, p, lw=0.8, label=label)
        if a.p_ref:
            ax.axhline(a.p_ref, color="k", ls="--", lw=1, label="hydrostatic rho g (H - y)")
        ax.set_xlabel("t [s]")
        ax.set_ylabel(f"p at probe '{a.probe}' [Pa]")
        ax.set_title(a.title)
        ax.grid(alpha=0.3)
        ax.legend()
        fig.tight_layout()
        fig.savefig(a.png, dpi=100)
    return 0


if __name__ == "__main__":
    sys.exit(main())
