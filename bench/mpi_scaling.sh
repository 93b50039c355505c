#!/usr/bin/env bash
# Strong scaling and halo counts of distributed runs (bench/README.md, "Distributed runs").
#   bench/mpi_scaling.sh [STEPS] [COUNT_STEPS]     (defaults 10 and 3)
# Times np 1 x 1 thread, np 1 x 2 threads (no mpirun) and mpirun -np 2 x 1 thread for
# bench/dam_break_3d.yaml and bench/mercury_cylinder_3d.yaml, then counts halo particles
# and bytes sent per rank and step at np 2, 4 and 8 (oversubscribed: counts, not times).
# Prints one line per run from its --summary-json.
set -euo pipefail
cd "$(dirname "$0")/.."
steps=${1:-10}
count_steps=${2:-3}
app=build/bin/armando
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
mpi=(mpirun --allow-run-as-root --oversubscribe)
export OMPI_MCA_mpi_yield_when_idle=1
line() {  # case label json
  /usr/bin/python3 - "$@" <<'PY'
import json, sys
case, label, f = sys.argv[1:4]
s = json.load(open(f))
p = s["parallel"]
n = s["particles"] / s["ranks"]
print("%-22s %-14s %8.3f s  %10.4g particle-steps/s  halo %8.0f a rank (%5.1f %% of owned)  "
      "%10.0f bytes a rank and step" % (case, label, s["wall_s"], s["particle_steps_per_s"],
      p["halo_per_rank"], 100 * p["halo_per_rank"] / n, p["bytes_per_rank_step"]))
PY
}
for case in dam_break_3d mercury_cylinder_3d; do
  yaml=bench/$case.yaml
  common=(run "$yaml" --quiet --overwrite --set output.checkpoint=false --set output.writers=[])
  OMP_NUM_THREADS=1 $app "${common[@]}" --steps "$steps" -o "$out/a" --summary-json "$out/a.json" >/dev/null
  line $case "np1 x 1 thr" "$out/a.json"
  OMP_NUM_THREADS=2 $app "${common[@]}" --steps "$steps" -o "$out/b" --summary-json "$out/b.json" >/dev/null
  line $case "np1 x 2 thr" "$out/b.json"
  OMP_NUM_THREADS=1 "${mpi[@]}" -np 2 $app "${common[@]}" --steps "$steps" -o "$out/c" --summary-json "$out/c.json" >/dev/null
  line $case "np2 x 1 thr" "$out/c.json"
  for np in 4 8; do
    OMP_NUM_THREADS=1 "${mpi[@]}" -np $np $app "${common[@]}" --steps "$count_steps" -o "$out/n$np" \
      --summary-json "$out/n$np.json" >/dev/null
    line $case "np$np (counts)" "$out/n$np.json"
  done
done
