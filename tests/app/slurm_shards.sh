#!/usr/bin/env bash
# A study in shards on a real single-node Slurm (scripts/slurm.sh: munged, slurmctld, slurmd on
# this machine, stopped on exit): a 6×6 two-link map in 3 shards and a 6-point sweep in 2 shards,
# each an `sbatch --array` of scripts/slurm-shards.sbatch, merged by payload-cli merge and
# compared byte for byte (CSV and JSON, --no-times) with the same study run here unsharded.
# Exit 77 (ctest SKIP_RETURN_CODE) when this user can neither be root nor use sudo -n.
#   slurm_shards.sh PAYLOAD_CLI SOURCE_DIR WORKDIR
set -euo pipefail
cli=$(realpath "$1") src=$(realpath "$2") work=$3
deadline_s=${PAYLOAD_SLURM_JOB_TIMEOUT:-150}  # s: both arrays queued, run and ended

if ! "$src/scripts/slurm.sh" check; then
  echo "SKIP: a single-node Slurm needs root or password-less sudo (packages, daemons as root)"
  exit 77
fi
rm -rf "$work"
mkdir -p "$work"
cd "$work"
state=$(mktemp -d /tmp/payload-slurm-test.XXXXXX)
# Ports of their own, so a cluster started by hand on the defaults is left alone.
export PAYLOAD_SLURMCTLD_PORT=16837 PAYLOAD_SLURMD_PORT=16838
cleanup() {
  local rc=$?
  if [ -n "${SLURM_CONF:-}" ]; then
    scancel --partition=main 2> /dev/null || true  # no task left running after the daemons
    n=0
    while [ "$n" -lt 40 ] && [ -n "$(squeue -h 2> /dev/null)" ]; do sleep 0.25; n=$((n + 1)); done
  fi
  "$src/scripts/slurm.sh" stop "$state" || rc=1
  [ "$rc" -eq 0 ] || { echo "--- logs in $state"; tail -n 20 "$state"/*.log 2> /dev/null || true; }
  [ "$rc" -ne 0 ] || rm -rf "$state"
  exit "$rc"
}
trap cleanup EXIT
trap 'exit 130' INT TERM
eval "$("$src/scripts/slurm.sh" start "$state")"  # exports SLURM_CONF
test -n "${SLURM_CONF:-}"

project="$src/models/twolink/twolink.json"
map=(map "$project" --grid 6x6 --no-times)
sweep=(sweep "$project" --param weights.W2 --values 0,0.05,0.25 --costates paper,exact --no-times)

# The same studies here, unsharded, on two threads.
"$cli" "${map[@]}" --threads 2 --csv local-map.csv --json > local-map.json 2> local-map.log
"$cli" "${sweep[@]}" --threads 2 --csv local-sweep.csv --json > local-sweep.json 2> local-sweep.log

export PAYLOAD_CLI="$cli"
sbatch_script="$src/scripts/slurm-shards.sbatch"
map_job=$(sbatch --parsable --array=0-2 -o 'map-%a.out' "$sbatch_script" map-parts "${map[@]}")
sweep_job=$(sbatch --parsable --array=0-1 -o 'sweep-%a.out' "$sbatch_script" sweep-parts "${sweep[@]}")
echo "submitted map job $map_job (3 tasks), sweep job $sweep_job (2 tasks)"
n=0
while [ -n "$(squeue -h -j "$map_job,$sweep_job" 2> /dev/null)" ]; do
  n=$((n + 1))
  if [ "$n" -gt $((deadline_s * 4)) ]; then
    echo "the jobs did not end within $deadline_s s:"
    squeue
    exit 1
  fi
  sleep 0.25
done
echo "both arrays ended after about $((n / 4)) s"
for k in 0 1 2; do grep -q "task $k of 3" "map-$k.out" || { echo "map task $k did not run:"; cat "map-$k.out"; exit 1; }; done
for k in 0 1; do grep -q "task $k of 2" "sweep-$k.out" || { echo "sweep task $k did not run:"; cat "sweep-$k.out"; exit 1; }; done

"$cli" merge merged-map.csv map-parts/part-*.csv
"$cli" merge --json map-parts/part-*.json > merged-map.json
"$cli" merge merged-sweep.csv sweep-parts/part-*.csv
"$cli" merge --json sweep-parts/part-*.json > merged-sweep.json
for f in map.csv map.json sweep.csv sweep.json; do
  cmp "local-$f" "merged-$f" || { echo "merged $f differs from the unsharded run"; exit 1; }
done
# The map has both kinds of cells, the sweep a payload per point.
grep -q ',unreachable,' merged-map.csv && grep -q ',found,' merged-map.csv
[ "$(grep -c ',found,' merged-sweep.csv)" -eq 6 ]
echo "slurm shards ok: map 36 cells in 3 shards, sweep 6 points in 2 shards, equal to the local runs"
