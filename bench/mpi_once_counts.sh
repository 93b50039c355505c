#!/usr/bin/env bash
# Each pair once under mpirun (nnps.pairs=once): the pair evaluations of all ranks against
# the serial run's, from the summary's pairs_once counters (bench/README.md, "Distributed
# runs"; docs/mpi.md): counts, not times, so oversubscribed ranks are fine.
#   bench/mpi_once_counts.sh [STEPS [RANKS...]]     (default 20 steps, ranks 2 3 4)
# Cases: the mpi tests' mercury cylinder (4 cm at dx = 2 mm, 1,570 particles, heated along a
# line), the 3D dam-break slice (1,947 particles, fixed walls) and the benchmark's mercury
# cylinder (bench/mercury_cylinder_3d.yaml, 208,000 particles). A pair across a cut is
# evaluated on both of its ranks (across_cut counts it on each); a halo particle's pairs
# with other halo particles, whose shares would all be dropped, are found by the search and
# skipped (halo_skipped). So evaluated - across_cut / 2 must equal the serial
# run's evaluations (the runs are bit for bit the serial one: the same steps and pairs); the
# script says FAIL where it does not. "before the skip" adds the skipped pairs back.
source "$(dirname "$0")/mpi_counts_common.sh"
steps=${1:-20}
[ $# -gt 0 ] && shift
ranks=("$@")
[ ${#ranks[@]} -gt 0 ] || ranks=(2 3 4)
slice=(tests/mpi/dam_break_slice.yaml)
once=(--steps "$steps" --quiet --overwrite --set nnps.pairs=once --set output.checkpoint=false
      --set 'output.writers=[]')
count() {  # label case-and-sets...
  local label=$1
  shift
  $app run "$@" "${once[@]}" -o "$out/r" --summary-json "$out/serial.json" >/dev/null
  for np in "${ranks[@]}"; do
    mpirun --allow-run-as-root --oversubscribe -np "$np" $app run "$@" "${once[@]}" \
      -o "$out/r" --summary-json "$out/np$np.json" >/dev/null
    /usr/bin/python3 - "$label" "$np" "$out/serial.json" "$out/np$np.json" <<'PY'
import json, sys
label, np, fs, fn = sys.argv[1], int(sys.argv[2]), sys.argv[3], sys.argv[4]
s, n = json.load(open(fs))["pairs_once"], json.load(open(fn))["pairs_once"]
serial, ev, across, halo = s["evaluated"], n["evaluated"], n["across_cut"], n["halo_skipped"]
if s["across_cut"] or s["halo_skipped"] or ev - across // 2 != serial or across % 2:
    sys.exit("FAIL %s np %d: serial %d, evaluated %d, across %d, halo skipped %d"
             % (label, np, serial, ev, across, halo))
print("| %s | %d | %d | %d | %d | %d | %.1f %% | %.1f %% |"
      % (label, np, serial, ev, across, halo, 100 * (ev + halo - serial) / serial,
         100 * (ev - serial) / serial))
PY
  done
}
echo "| case | ranks | serial evaluations | evaluated, all ranks | of these across a cut | halo-halo skipped | extra / serial before the skip | extra / serial now |"
echo "|---|---|---|---|---|---|---|---|"
count "mercury 1.6k" "${mercury[@]}"
count "dam break slice 1.9k" "${slice[@]}"
count "mercury cylinder 208k" bench/mercury_cylinder_3d.yaml
