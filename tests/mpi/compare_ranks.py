#!/usr/bin/python3
"""Run one case serially and under mpirun -np N for each N; compare the final checkpoints
field by field (particles matched by id) and check the decomposition did its work.

  compare_ranks.py --app ARMANDO --mpirun MPIEXEC --case CASE.yaml --out DIR
                   [--steps 60] [--ranks 1 2 3 4] [--set KEY=VALUE ...] [--tolerance 0]

Tolerance 0 means bit for bit. Every run takes the gather pass (nnps.pairs=gather), or with
--pairs once each pair once (--pairs default: the case's choice, once where every term has
a pair form); then the serial run is also made with the gather pass and must differ from
the once run (the two sum in different orders), so that an equality of the distributed
runs with the serial once run shows they took each pair once too; and the summary's pair
counts (pairs_once) must add up: every rank's evaluations less half of those across a cut
are the serial run's, with more than one rank some across a cut and some halo-halo pairs
skipped. With more than one rank the run must have migrated particles
across subdomains and re-balanced at least once (run summary, --summary-json). No rank of a
fresh setup on N ranks may build more than its part of each of the R particle regions
(summary's parallel.setup_built: at most N_particles / N + R, a region's part being
rounded up by at most one), nor hold more than that or its share after the first cut
(parallel.setup_peak; --cut-slack). A restart on N ranks must hold on no rank more than
its share of the particles (setup_peak): each rank reads only its rows of the checkpoint.
"""
import json
import os
import subprocess
import sys

import h5py
import numpy as np
import yaml

import mpi_script


def run(cmd, env=None):
    r = subprocess.run(cmd, capture_output=True, text=True, env=env)
    if r.returncode != 0:
        sys.exit("FAIL: %s\nexit %d\n%s%s" % (" ".join(cmd), r.returncode, r.stdout, r.stderr))
    return r


def final_checkpoint(folder):
    names = sorted(n for n in os.listdir(folder) if n.startswith("checkpoint_") and n.endswith(".h5"))
    if not names:
        sys.exit("FAIL: no checkpoint in " + folder)
    return os.path.join(folder, names[-1])


def load(path):
    """Every dataset of the checkpoint (per-particle rows in id order) and every attribute
    (the scalars: step, time, dt, the integrator's state)."""
    out = {}
    with h5py.File(path, "r") as f:
        ids = f["particles/id"][()]
        order = np.argsort(ids, kind="stable")
        n = len(ids)

        def visit(name, obj):
            for k, v in obj.attrs.items():
                out[name + "@" + k] = v
            if isinstance(obj, h5py.Dataset):
                a = obj[()]
                if a.ndim >= 1 and a.shape[0] == n:
                    a = a[order]
                out[name] = a
        f.visititems(visit)
        for k, v in f.attrs.items():
            out["@" + k] = v
    return out


# Scalars that sum the ranks' partial sums over their particles (the energy the sources
# deposited, a diagnostic the run only adds to): equal to the serial sum but for the order
# of the additions (docs/mpi.md, "Same answer"), so within a few ulps, not bit for bit.
RANK_SUMS = {"checkpoint/scalars@sources.energy": 1e-13}


def compare(ref, got, tolerance):
    """Differences of `got` from `ref` (messages) and the largest relative difference."""
    diffs, worst = [], 0.0
    for k, r in ref.items():
        if k.endswith("@case") or k.endswith("@case_text"):
            continue
        if k not in got:
            diffs.append("%s missing" % k)
            continue
        g = got[k]
        if k in RANK_SUMS:
            rel = abs(float(g) - float(r)) / max(1e-300, abs(float(r)))
            if rel > max(tolerance, RANK_SUMS[k]):
                diffs.append("%s differs by %.3g (relative; a sum over ranks)" % (k, rel))
            continue
        if isinstance(r, np.ndarray) and r.dtype.kind == "f":
            if r.shape != g.shape:
                diffs.append("%s shape %s, serial %s" % (k, g.shape, r.shape))
                continue
            scale = max(1e-300, float(np.max(np.abs(r)))) if r.size else 1.0
            diff = float(np.max(np.abs(g - r))) / scale if r.size else 0.0
            worst = max(worst, diff)
            if diff > tolerance:
                diffs.append("%s differs by %.3g (relative to its largest value)" % (k, diff))
        elif not np.array_equal(np.asarray(r), np.asarray(g)):
            diffs.append("%s differs" % k)
    return diffs, worst


def once_count_failures(n, serial, summary):
    """Each pair once (summary's pairs_once): a pair across a cut is evaluated on both of its
    ranks (across_cut counts it on each), a pair of two halo particles is skipped
    (halo_skipped), every other pair is evaluated on one rank; so the evaluations of all ranks
    less half the cut pairs are the serial run's (the same steps: the runs are bit for bit)."""
    if "pairs_once" not in serial:
        return []
    s, p = serial["pairs_once"], summary.get("pairs_once")
    if p is None:
        return ["np %d: the serial run took each pair once, this one has no pairs_once" % n]
    out = []
    if s["across_cut"] or s["halo_skipped"]:
        out.append("serial run: across_cut %d, halo_skipped %d, not 0"
                   % (s["across_cut"], s["halo_skipped"]))
    if p["across_cut"] % 2 or p["evaluated"] - p["across_cut"] // 2 != s["evaluated"]:
        out.append("np %d: %d pair evaluations, %d across a cut: not the serial %d + half of them"
                   % (n, p["evaluated"], p["across_cut"], s["evaluated"]))
    if n > 1 and (p["across_cut"] == 0 or p["halo_skipped"] == 0):
        out.append("np %d: across_cut %d, halo_skipped %d: no pair across a cut or none skipped"
                   % (n, p["across_cut"], p["halo_skipped"]))
    print("np %d: each pair once: %d evaluations (serial %d, +%.1f %%), %d across a cut, %d "
          "halo-halo pairs skipped" % (n, p["evaluated"], s["evaluated"],
                                       100.0 * (p["evaluated"] - s["evaluated"]) / s["evaluated"],
                                       p["across_cut"], p["halo_skipped"]))
    return out


def setup_share_failures(n, summary, regions, slack):
    """A fresh setup on n ranks: each rank builds its part of every region, never the whole
    set; after the first cut it holds about its share: the cut by count falls between
    lattice planes, a plane of the 3D dam-break slice being ~10 % of a share at np 4
    (`slack`)."""
    total = summary["particles"]
    par = summary["parallel"]
    built = par.get("setup_built", [])
    bound = total / n + regions
    out = []
    if len(built) != n:
        out.append("np %d: summary gives setup_built for %d ranks" % (n, len(built)))
    for r, b in enumerate(built):
        if b > bound:
            out.append("np %d: rank %d built %d of the %d particles in setup, more than its "
                       "part %.1f (N / np + %d regions)" % (n, r, b, total, bound, regions))
    share = -(-total // n)
    if par["setup_peak"] > max(bound, share * (1.0 + slack) + 1):
        out.append("np %d: a rank held %d of the %d particles during setup, more than its "
                   "share %d (+%g after the first cut) or part %.1f"
                   % (n, par["setup_peak"], total, share, slack, bound))
    print("np %d: setup built %s of %d particles (bound %.1f), peak %d"
          % (n, built, total, bound, par["setup_peak"]))
    return out


def main():
    ap = mpi_script.parser()
    ap.add_argument("--steps", type=int, default=60)
    ap.add_argument("--ranks", type=int, nargs="+", default=[1, 2, 3, 4])
    ap.add_argument("--set", action="append", default=[])
    ap.add_argument("--tolerance", type=float, default=0.0)
    ap.add_argument("--cut-slack", type=float, default=0.25,
                    help="a rank of a fresh setup may hold this fraction above its share "
                         "after the first cut (which falls between lattice planes)")
    ap.add_argument("--setup-only", action="store_true",
                    help="a few steps to check a setup path: no crossing or re-balance needed")
    ap.add_argument("--pairs", choices=["gather", "once", "default"], default="gather",
                    help="nnps.pairs of every run (default: not set, the case's choice)")
    ap.add_argument("--whole-setup", action="store_true",
                    help="the case's setup needs every particle (a ghost boundary's "
                         "regularise): every rank must build the whole set, then keep its share")
    ap.add_argument("--restart-from", type=int, default=0,
                    help="also write a checkpoint at --restart-step with this many ranks and "
                         "restart it with each of --restart-with (1: without mpirun)")
    ap.add_argument("--restart-with", type=int, nargs="*", default=[])
    ap.add_argument("--restart-step", type=int, default=0)
    ap.add_argument("--peak-slack", type=float, default=0.02,
                    help="a restarting rank may hold this fraction above its share of the "
                         "particles (the bisection's cut falls between particles)")
    a = ap.parse_args()
    env = mpi_script.rank_env()
    sets = [] if a.pairs == "default" else ["--set", "nnps.pairs=" + a.pairs]
    for s in a.set:
        sets += ["--set", s]
    common = [a.case, "--steps", str(a.steps), "--overwrite", "--quiet"] + sets
    ref_dir = os.path.join(a.out, "serial")
    run([a.app, "run"] + common + ["--output", ref_dir,
                                   "--summary-json", os.path.join(a.out, "serial.json")], env)
    ref = load(final_checkpoint(ref_dir))
    if a.pairs != "gather":
        gather_dir = os.path.join(a.out, "serial_gather")
        run([a.app, "run"] + common + ["--set", "nnps.pairs=gather", "--output", gather_dir], env)
        if not compare(ref, load(final_checkpoint(gather_dir)), 0.0)[0]:
            sys.exit("FAIL: the serial run with nnps.pairs=%s equals the gather run bit for bit: "
                     "it did not take each pair once, or this case cannot tell" % a.pairs)
        print("serial: each pair once differs from the gather pass in the last bits, as it must")
    case_text = ref["checkpoint@case_text"]
    regions = len(yaml.safe_load(case_text.decode() if isinstance(case_text, bytes)
                                 else str(case_text))["particles"])
    failures = []
    for n in a.ranks:
        d = os.path.join(a.out, "np%d" % n)
        summary = os.path.join(a.out, "np%d.json" % n)
        run([a.mpirun, "--allow-run-as-root", "--oversubscribe", "-np", str(n), a.app, "run"] +
            common + ["--output", d, "--summary-json", summary], env)
        s = json.load(open(summary))
        if s["ranks"] != n:
            failures.append("np %d: summary says %s ranks" % (n, s["ranks"]))
        par = s["parallel"]
        if n > 1 and par["crossed"] <= 0 and not a.setup_only:
            failures.append("np %d: no particle crossed a subdomain border" % n)
        if n > 1 and par["rebalances"] < 1 and not a.setup_only:
            failures.append("np %d: the domain was never re-balanced" % n)
        diffs, worst = compare(ref, load(final_checkpoint(d)), a.tolerance)
        failures += ["np %d: %s" % (n, x) for x in diffs]
        failures += once_count_failures(n, json.load(open(os.path.join(a.out, "serial.json"))), s)
        if n > 1 and a.whole_setup:
            built = par.get("setup_built", [])
            if built != [s["particles"]] * n:
                failures.append("np %d: setup_built %s, not the whole set of %d on each rank"
                                % (n, built, s["particles"]))
        elif n > 1:
            failures += setup_share_failures(n, s, regions, a.cut_slack)
        print("np %d: %d datasets, largest relative difference %.3g, crossed %d, re-balanced "
              "%d, halo %.1f a rank, %.0f bytes a rank and step, setup peak %d of %d particles"
              % (n, len(ref), worst, par["crossed"], par["rebalances"], par["halo_per_rank"],
                 par["bytes_per_rank_step"], par["setup_peak"], s["particles"]))
    if a.restart_from:
        d = os.path.join(a.out, "written_np%d" % a.restart_from)
        run([a.mpirun, "--allow-run-as-root", "--oversubscribe", "-np", str(a.restart_from), a.app,
             "run"] + common + ["--output", d, "--set",
                                "output.checkpoint_every=%d" % a.restart_step], env)
        ckpt = os.path.join(d, "checkpoint_%06d.h5" % a.restart_step)
        for n in a.restart_with:
            rd = os.path.join(a.out, "restart_np%d_from_np%d" % (n, a.restart_from))
            summary = rd + ".json"
            cmd = [a.app, "run"] + common + ["--output", rd, "--restart", ckpt,
                                             "--summary-json", summary]
            if n > 1:
                cmd = [a.mpirun, "--allow-run-as-root", "--oversubscribe", "-np", str(n)] + cmd
            run(cmd, env)
            diffs, _ = compare(ref, load(final_checkpoint(rd)), 0.0)
            what = "restart of the np %d checkpoint at step %d on %d rank(s)" % (
                a.restart_from, a.restart_step, n)
            failures += ["%s: %s" % (what, x) for x in diffs]
            if not diffs:
                print(what + ": equals the uninterrupted serial run bit for bit")
            # No rank holds the whole set: each reads its rows of the file, then the cut
            # moves them to their owners, whose counts the bisection balances.
            total = json.load(open(summary))["particles"]
            peak = json.load(open(summary))["parallel"]["setup_peak"]
            share = -(-total // n)
            print("%s: at most %d of the %d particles on a rank during setup (share %d)"
                  % (what, peak, total, share))
            if peak > share * (1.0 + a.peak_slack) + 1:
                failures.append("%s: a rank held %d particles during setup, more than its "
                                "share %d of %d (+%g)" % (what, peak, share, total, a.peak_slack))
    if failures:
        print("\n".join("FAIL: " + f for f in failures))
        return 1
    print("OK: np %s equal the serial run (tolerance %g)" % (a.ranks, a.tolerance))
    return 0


if __name__ == "__main__":
    sys.exit(main())
