#!/usr/bin/env python3
"""Cost per particle-step vs N for the mercury cylinder (bench/mercury_cylinder_3d.yaml).

Runs `armando run --steps K --summary-json` at several lattice sizes nxy (particles across
the diameter; dx = 0.02 / nxy, 8 nxy layers along the axis) and prints a Markdown table:
particles, mean neighbours, particle-steps/s, ns per particle-step, ns per pair, peak RSS
per particle, and the phase split. Medians over --repeat runs.

  python3 bench/bench_scaling.py --armando build-perf/bin/armando --nxy 12 20 32 44 54
"""
import argparse
import json
import os
import statistics
import subprocess
import tempfile


def run(exe, case, nxy, steps, threads, extra=()):
    with tempfile.TemporaryDirectory() as d:
        s = os.path.join(d, "s.json")
        env = dict(os.environ, OMP_NUM_THREADS=str(threads))
        cmd = [exe, "run", case, "--quiet", "--steps", str(steps), "--output", os.path.join(d, "out"),
               "--summary-json", s, "--set", f"particles.0.dx={0.02 / nxy:.10g}", *extra]
        subprocess.run(cmd, check=True, env=env, stdout=subprocess.DEVNULL)
        with open(s) as f:
            return json.load(f)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--armando", default="build-perf/bin/armando")
    ap.add_argument("--case", default="bench/mercury_cylinder_3d.yaml")
    ap.add_argument("--nxy", type=int, nargs="+", default=[12, 20, 32, 44, 54])
    ap.add_argument("--steps", type=int, default=10)
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--json", help="also write all summaries here")
    a = ap.parse_args()
    rows, everything = [], []
    print("| nxy | particles | neighbours | particle-steps/s | ns/particle-step | ns/pair (x threads) "
          "| bytes/particle | forces % | neighbours % | eos % | integration % |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for nxy in a.nxy:
        runs = [run(a.armando, a.case, nxy, a.steps, a.threads) for _ in range(a.repeat)]
        everything.append({"nxy": nxy, "runs": runs})
        med = sorted(runs, key=lambda r: r["particle_steps_per_s"])[len(runs) // 2]
        ps = statistics.median(r["particle_steps_per_s"] for r in runs)
        n, nb = med["particles"], med["mean_neighbours"]
        ph = med["phases"]
        tot = sum(ph.values()) or 1.0
        rss = statistics.median(r["peak_rss_bytes"] for r in runs) / n
        print(f"| {nxy} | {n} | {nb:.0f} | {ps:.3g} | {1e9 / ps:.0f} | {1e9 * a.threads / (ps * nb):.2f} "
              f"| {rss:.0f} | {100 * ph['forces'] / tot:.0f} | {100 * ph['neighbours'] / tot:.0f} "
              f"| {100 * ph['eos'] / tot:.0f} | {100 * ph['integration'] / tot:.0f} |", flush=True)
    if a.json:
        with open(a.json, "w") as f:
            json.dump(everything, f, indent=1)


if __name__ == "__main__":
    main()
