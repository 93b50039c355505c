#!/bin/bash
# Threads on a machine already loaded by other work: wall time of STEPS steps of a small case
# at 1 and 2 threads, with LOAD busy loops running beside it (default 2, one per core of the
# development machine), interleaved REPEATS times; prints each run and the medians.
#
#   bench/loaded_machine.sh BUILD [repeats] [load] [steps]     e.g. build 3 2 100
#
# Extra environment (OMP_WAIT_POLICY, GOMP_SPINCOUNT) passes through to armando.
set -euo pipefail
build=${1:?build folder}
repeats=${2:-3}
load=${3:-2}
steps=${4:-100}
here=$(cd "$(dirname "$0")/.." && pwd)
tmp=$(mktemp -d)
busy=()
cleanup() {
  for p in "${busy[@]}"; do kill "$p" 2>/dev/null || true; done
  rm -rf "$tmp"
}
trap cleanup EXIT
for _ in $(seq "$load"); do
  (while :; do :; done) &
  busy+=($!)
done

for r in $(seq "$repeats"); do
  for t in 1 2; do
    start=$(date +%s.%N)
    OMP_NUM_THREADS=$t "$build/bin/armando" run "$here/configs/dam_break_2d_fixed.yaml" \
      --steps "$steps" --quiet --output "$tmp/out" --overwrite --set 'output.writers=[]' \
      >/dev/null
    end=$(date +%s.%N)
    echo "threads $t $(echo "$end - $start" | bc)" | tee -a "$tmp/runs.txt"
  done
done
echo "load: $load busy loops; medians of $repeats (s):"
for t in 1 2; do
  grep "^threads $t " "$tmp/runs.txt" | awk '{print $3}' | sort -n |
    awk -v t="$t" '{a[NR]=$1} END {print "  threads " t ": " a[int((NR+1)/2)]}'
done
