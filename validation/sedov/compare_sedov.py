#!/usr/bin/python3
"""Compare an armando 2D/3D point-blast snapshot with the Sedov-Taylor solution.

Particles are binned by distance from the centre; the run's shock radius is the radius
of the peak of the binned mean density (refined by a parabola through the peak bin and
its neighbours) and is compared with the exact R(t) = xi0 (E t^2/rho0)^(1/(nu+2)).
The density profile error is the mean over bins inside R(t) of
|<rho>_bin - <rho_exact>_bin| / rho_shock, with the exact value averaged over the same
particles.  Units: any consistent set (SI: E in J for 3D, J/m for 2D, i.e. per unit depth).

Exit status: 0 when the relative shock-radius error <= --max-shock-radius-error (and the
profile error <= --max-profile-error when that is given), 1 when not, 2 on bad input."""
import argparse
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.dirname(HERE))
from sedov_exact import SedovSolution  # noqa: E402
from common import metrics as mx  # noqa: E402
from common.snapshot import SnapshotError, read_csv, require  # noqa: E402


def parse_args(argv):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("csv", help="armando CSV snapshot with x, y[, z], rho (vx, vy[, vz], p optional)")
    ap.add_argument("--t", type=float, required=True, help="time of the snapshot since the blast")
    ap.add_argument("--E", type=float, required=True, help="blast energy (3D: total; 2D: per unit depth)")
    ap.add_argument("--rho0", type=float, required=True, help="ambient density")
    ap.add_argument("--gamma", type=float, default=1.4)
    ap.add_argument("--dim", type=int, choices=(2, 3), help="2 cylindrical, 3 spherical (default: from columns)")
    ap.add_argument("--centre", "--center", type=float, nargs="+", help="blast centre (default origin)")
    ap.add_argument("--nbins", type=int, default=100,
                    help="radial bins out to --rmax (default 100; the peak estimate is biased inwards "
                         "by up to about one bin width)")
    ap.add_argument("--shock-estimator", choices=("peak", "halfmax"), default="peak",
                    help="run's shock radius used in the check: radius of peak binned density "
                         "(default) or the half-maximum radius outside the peak")
    ap.add_argument("--rmax", type=float, help="outer radius of the bins (default 1.5 R(t))")
    ap.add_argument("--max-shock-radius-error", type=float, default=0.05,
                    help="tolerance on |R_run - R_exact| / R_exact (default 0.05)")
    ap.add_argument("--max-profile-error", type=float,
                    help="tolerance on the mean normalised density profile error (default: report only)")
    ap.add_argument("--max-peak-density-deficit", type=float,
                    help="tolerance on 1 - (peak binned density)/(exact post-shock density) "
                         "(default: report only)")
    ap.add_argument("--plot", help="write a PNG (density, radial velocity, pressure vs r)")
    ap.add_argument("--json", help="write the metrics as JSON")
    ap.add_argument("--case", default="sedov", help="case name recorded in the JSON")
    return ap.parse_args(argv)


def peak_radius(centres, values):
    """Radius of the maximum of a binned profile, refined by a parabola through 3 bins."""
    ok = np.isfinite(values)
    if not ok.any():
        return float("nan"), -1
    i = int(np.nanargmax(values))
    r = centres[i]
    if 0 < i < len(values) - 1 and ok[i - 1] and ok[i + 1]:
        y0, y1, y2 = values[i - 1], values[i], values[i + 1]
        den = y0 - 2.0 * y1 + y2
        if den < 0.0:
            r = r + 0.5 * (y0 - y2) / den * (centres[1] - centres[0])
    return float(r), i


def bin_means(r, values, edges):
    idx = np.digitize(r, edges) - 1
    n = len(edges) - 1
    keep = (idx >= 0) & (idx < n)
    count = np.bincount(idx[keep], minlength=n).astype(float)
    total = np.bincount(idx[keep], weights=values[keep], minlength=n)
    with np.errstate(invalid="ignore", divide="ignore"):
        return np.where(count > 0, total / np.maximum(count, 1), np.nan), count


def main(argv=None):
    a = parse_args(sys.argv[1:] if argv is None else argv)
    try:
        snap = read_csv(a.csv)
        require(snap, a.csv, "x", "y", "rho")
        dim = a.dim or (3 if "z" in snap else 2)
        if dim == 3:
            require(snap, a.csv, "z")
    except SnapshotError as exc:
        print("compare_sedov: error: %s" % exc, file=sys.stderr)
        return 2
    axes = ["x", "y", "z"][:dim]
    centre = np.zeros(dim) if a.centre is None else np.asarray(a.centre, dtype=float)
    if centre.shape != (dim,):
        print("compare_sedov: error: --centre needs %d numbers" % dim, file=sys.stderr)
        return 2
    if a.t <= 0 or a.E <= 0 or a.rho0 <= 0:
        print("compare_sedov: error: --t, --E and --rho0 must be > 0", file=sys.stderr)
        return 2

    X = np.stack([snap[k] - c for k, c in zip(axes, centre)], axis=1)
    r = np.sqrt((X * X).sum(axis=1))
    rho = snap["rho"]
    vr = None
    if all(("v" + k) in snap for k in axes):
        V = np.stack([snap["v" + k] for k in axes], axis=1)
        with np.errstate(invalid="ignore", divide="ignore"):
            vr = np.where(r > 0, (V * X).sum(axis=1) / np.where(r > 0, r, 1.0), 0.0)
    p = snap.get("p")

    sol = SedovSolution(dim, a.gamma)
    R = sol.shock_radius(a.t, a.E, a.rho0)
    rho_s, u_s, p_s = sol.post_shock(a.t, a.E, a.rho0)
    ex_rho, ex_u, ex_p, _ = sol.profiles(r, a.t, a.E, a.rho0)

    rmax = a.rmax or 1.5 * R
    edges = np.linspace(0.0, rmax, a.nbins + 1)
    centres = 0.5 * (edges[1:] + edges[:-1])
    mean_rho, count = bin_means(r, rho, edges)
    mean_ex, _ = bin_means(r, ex_rho, edges)
    R_peak, ipk = peak_radius(centres, mean_rho)
    # half-maximum radius outside the peak: less sensitive to the smoothed peak shape
    R_half = float("nan")
    if ipk >= 0:
        half = 0.5 * (mean_rho[ipk] + a.rho0)
        for j in range(ipk, len(centres) - 1):
            y0, y1 = mean_rho[j], mean_rho[j + 1]
            if np.isfinite(y0) and np.isfinite(y1) and y0 >= half > y1:
                R_half = float(centres[j] + (y0 - half) / (y0 - y1) * (centres[j + 1] - centres[j]))
                break
    inside = (centres < R) & (count > 0)
    prof_err = float(np.mean(np.abs(mean_rho[inside] - mean_ex[inside])) / rho_s) if inside.any() else float("nan")

    m = {
        "dim": float(dim), "n_particles": float(len(r)), "xi0": sol.xi0,
        "shock_radius_exact": R, "shock_radius_run": R_peak,
        "shock_radius_rel_error": abs(R_peak - R) / R,
        "shock_radius_halfmax_run": R_half,
        "peak_density_run": float(mean_rho[ipk]) if ipk >= 0 else float("nan"),
        "peak_density_exact": rho_s,
        "peak_density_ratio": float(mean_rho[ipk] / rho_s) if ipk >= 0 else float("nan"),
        "mean_density_profile_error": prof_err,
        "bin_width": float(edges[1] - edges[0]),
    }
    if a.shock_estimator == "halfmax":
        m["shock_radius_run"] = R_half
        m["shock_radius_rel_error"] = abs(R_half - R) / R
    checks = [mx.check("shock_radius_rel_error", m["shock_radius_rel_error"], a.max_shock_radius_error)]
    if a.max_profile_error is not None:
        checks.append(mx.check("mean_density_profile_error", prof_err, a.max_profile_error))
    m["peak_density_deficit"] = 1.0 - m["peak_density_ratio"]
    if a.max_peak_density_deficit is not None:
        checks.append(mx.check("peak_density_deficit", m["peak_density_deficit"], a.max_peak_density_deficit))

    plots = []
    if a.plot:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt

        rr = np.linspace(0.0, rmax, 1500)
        e_rho, e_u, e_p, _ = sol.profiles(rr, a.t, a.E, a.rho0)
        panels = [("density", rho, e_rho), ("radial velocity", vr, e_u), ("pressure", p, e_p)]
        fig, axs = plt.subplots(1, 3, figsize=(14, 4.2))
        sub = np.random.default_rng(0).permutation(len(r))[:20000]  # keep the PNG light
        for ax, (lab, num, ex) in zip(axs, panels):
            if num is None:
                ax.text(0.5, 0.5, "no data", ha="center", transform=ax.transAxes)
            else:
                ax.plot(r[sub], num[sub], ".", ms=1.5, alpha=0.4, color="tab:blue", label="armando particles")
                mb, _ = bin_means(r, num, edges)
                ax.plot(centres, mb, "o-", ms=3, color="tab:orange", lw=1, label="bin mean")
            ax.plot(rr, ex, "k-", lw=1.2, label="Sedov exact")
            ax.axvline(R, color="k", ls=":", lw=0.8)
            ax.set_xlabel("r")
            ax.set_ylabel(lab)
            ax.set_xlim(0, rmax)
            ax.grid(alpha=0.3)
        axs[0].axvline(m["shock_radius_run"], color="tab:orange", ls="--", lw=0.8)
        axs[0].legend(loc="upper left", fontsize=8)
        fig.suptitle("%s: %dD, t = %g, R_exact = %.4g, R_run = %.4g (%.1f%%)"
                     % (a.case, dim, a.t, R, m["shock_radius_run"], 100 * m["shock_radius_rel_error"]))
        fig.tight_layout()
        os.makedirs(os.path.dirname(os.path.abspath(a.plot)), exist_ok=True)
        fig.savefig(a.plot, dpi=100)
        plt.close(fig)
        plots.append(a.plot)
    params = {"t": a.t, "E": a.E, "rho0": a.rho0, "gamma": a.gamma, "dim": dim,
              "shock_estimator": a.shock_estimator,
              "centre": centre.tolist(), "nbins": a.nbins, "rmax": rmax}
    if a.json:
        mx.write(a.json, a.case, "validation/sedov/compare_sedov.py", a.csv, params, m, checks, plots)

    print("R_exact %.6g  R_run(peak) %.6g  rel. error %.3e  R_run(half-max) %.6g"
          % (R, R_peak, m["shock_radius_rel_error"], R_half))
    print("peak density %.4g (exact post-shock %.4g)  mean profile error %.4e"
          % (m["peak_density_run"], rho_s, prof_err))
    failed = [c for c in checks if not c["pass"]]
    if failed:
        for c in failed:
            print("compare_sedov: FAIL: %s = %.4e > %.4e" % (c["metric"], c["value"], c["tolerance"]))
        return 1
    print("compare_sedov: PASS")
    return 0


if __name__ == "__main__":
    sys.exit(main())
