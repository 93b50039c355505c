#!/usr/bin/python3
"""The setup's memory check under mpirun adds the shares of a node's ranks and compares the
sum with that node's memory (ARMANDO_NODE_MEMORY declares it here, so the test can put the
limit on either side of the figures).

The Sod tube (440 particles) on 2 ranks of this one machine: each rank needs its base
(48 MiB) and its 220 particles, so the node's two ranks ~96 MiB, while the whole case run
serially needs ~40 MiB. With 60 MiB declared the serial run goes on and the 2-rank run is
refused (exit 2, one message naming the node, its ranks and the figures); with
--no-memory-check it runs; with 200 MiB it runs; a declared size that is not one is bad
input.

A case larger than one node that fits when split over two: a 1D tube of 200,001 particles
needs ~212 MiB as one process (40 MiB and 900 B a particle); 4 ranks, two a node
(ARMANDO_RANKS_PER_NODE=2 counts the machine's ranks as nodes of two), need ~182 MiB a node
(2 x 48 MiB and half the particles). With 200 MiB declared a node, the serial run is refused,
the 4 ranks on one node are refused (~364 MiB), and the 4 ranks on two nodes run. A refusal
comes before any particle is made.

  node_memory.py --app ARMANDO --mpirun MPIEXEC --case sod.yaml --out DIR
"""
import os
import re
import socket
import subprocess
import sys

import mpi_script

# 200,001 particles on [0, 2] (dx 1e-5): cheap per particle (1D), large in the estimate.
TUBE = """name: tube
dimension: 1
kernel: cubic_spline
nnps: linked_list
density: summation
smoothing: constant
integrator: leapfrog
time: {dt: 1.0e-8, steps: 2}
materials:
  gas: {eos: ideal_gas, gamma: 1.4, rho0: 1.0}
particles:
  - {shape: box, min: [0.0], max: [2.0], dx: 1.0e-5, offset: node, rho: 1.0, e: 2.5, h: 2.0e-5}
terms:
  - {type: pressure, form: squares}
output:
  checkpoint: false
  writers: []
"""


def main():
    ap = mpi_script.parser()
    a = ap.parse_args()
    base = mpi_script.rank_env()
    failures = []

    def run(ranks, memory, extra=(), case=a.case, per_node=None):
        env = dict(base, ARMANDO_NODE_MEMORY=memory)
        env.pop("ARMANDO_RANKS_PER_NODE", None)
        if per_node is not None:
            env["ARMANDO_RANKS_PER_NODE"] = str(per_node)
        out_dir = os.path.join(a.out, "%s_np%d_%s_%s%s" % (
            os.path.basename(case).split(".")[0], ranks, memory, per_node, "_".join(extra)))
        cmd = [a.app, "run", case, "--steps", "2", "--overwrite", "--quiet", "--output",
               out_dir, "--set", "output.writers=[]", "--set", "output.checkpoint=false"]
        cmd += list(extra)
        if ranks > 1:
            cmd = [a.mpirun, "--allow-run-as-root", "--oversubscribe", "-x",
                   "ARMANDO_NODE_MEMORY", "-np", str(ranks)] + cmd
            if per_node is not None:
                cmd[5:5] = ["-x", "ARMANDO_RANKS_PER_NODE"]
        try:
            r = subprocess.run(cmd, capture_output=True, text=True, env=env, timeout=300)
        except subprocess.TimeoutExpired:
            sys.exit("FAIL: %s hung" % " ".join(cmd))
        return r.returncode, r.stdout + r.stderr

    def expect(what, got, rc, text=None, count=1):
        code, out = got
        ok = code == rc and (text is None or len(re.findall(text, out)) == count)
        print("%s: exit %d%s" % (what, code, "" if ok else "\n" + out))
        if not ok:
            failures.append("%s: exit %d (expected %d)%s" % (
                what, code, rc, "" if text is None else ", wanting %d x /%s/" % (count, text)))

    expect("serial, 60 MiB declared (the whole case ~40 MiB)", run(1, "60M"), 0)
    node = re.escape(socket.gethostname().split(".")[0])
    want = (r"node %s[^ ]* \(ranks 0-1 of 2\): its 2 ranks need about 96 MiB for 440 "
            r"particles \(the whole case about 40 MiB\) but only 60 MiB of memory are "
            r"available there" % node)
    expect("np 2, 60 MiB declared (2 ranks' shares ~96 MiB)", run(2, "60M"), 2, want)
    expect("np 2, 60 MiB declared, --no-memory-check", run(2, "60M", ["--no-memory-check"]), 0)
    expect("np 2, 200 MiB declared", run(2, "200M"), 0)
    expect("np 2, a size that is not one", run(2, "lots"), 2,
           r"ARMANDO_NODE_MEMORY=lots: expected a size in bytes")

    os.makedirs(a.out, exist_ok=True)
    tube = os.path.join(a.out, "tube.yaml")
    with open(tube, "w") as f:
        f.write(TUBE)
    expect("tube, serial, 200 MiB declared (~212 MiB needed)", run(1, "200M", case=tube), 2,
           r"the case needs about 212 MiB for 200001 particles")
    want = (r"node %s[^ ]* \(ranks 0-3 of 4\): its 4 ranks need about 364 MiB for 200001 "
            r"particles \(the whole case about 212 MiB\) but only 200 MiB" % node)
    expect("tube, np 4 on one node, 200 MiB declared", run(4, "200M", case=tube), 2, want)
    expect("tube, np 4, two ranks a node, 200 MiB a node (~182 MiB each)",
           run(4, "200M", case=tube, per_node=2), 0)
    expect("tube, np 4, two ranks a node, 150 MiB a node", run(4, "150M", case=tube, per_node=2),
           2, r"node %s[^ ]*/0 \(ranks 0-1 of 4\): its 2 ranks need about 182 MiB" % node)
    expect("np 2, ARMANDO_RANKS_PER_NODE not a count", run(2, "200M", per_node="two"), 2,
           r"ARMANDO_RANKS_PER_NODE=two: expected a whole number")
    return mpi_script.finish(failures,
                             "the node's ranks' shares are checked against the node's memory")


if __name__ == "__main__":
    sys.exit(main())
