#!/bin/sh
# One task of a Slurm job array running a study in shards: array task K of N runs
#   payload-cli VERB PROJECT ARGS... --shard K/N --threads C --csv OUT/part-K.csv --json > OUT/part-K.json
# (C: the task's CPUs, --cpus-per-task, default 1). Submit from the folder the paths are relative to:
#   sbatch --array=0-$((N - 1)) scripts/slurm-shards.sbatch OUT VERB PROJECT [ARGS...]
# and when every task has ended:
#   payload-cli merge OUT/VERB.csv OUT/part-*.csv          (or: merge --json OUT/part-*.json)
# The array must start at 0 and have no gaps (--array=0-7, not 1-8 or 0-7:2): N is its size;
# with SHARDS=N in the environment, any tasks of the N (re-running one: SHARDS=8 sbatch --array=3).
# payload-cli is taken from $PAYLOAD_CLI (sbatch passes the environment on), else from PATH.
# A map task whose part is already there (OUT/part-K.csv, or the OUT/part-K.csv.partial journal of
# a task that was stopped) continues from it (--resume): re-submitting the array finishes a map.
# A task exits 0 when its part is written (complete, or with the cells a cancel left: merge says
# which are missing), 2 on bad input.
#SBATCH --job-name=payload-shards
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=1
#SBATCH --output=slurm-%A_%a.out
set -eu
if [ "$#" -lt 3 ]; then
  echo "usage: sbatch --array=0-(N-1) slurm-shards.sbatch OUT VERB PROJECT [ARGS...]" >&2
  exit 2
fi
out=$1
shift
k=${SLURM_ARRAY_TASK_ID:?not an array task: submit with sbatch --array=0-N-1}
if [ -n "${SHARDS:-}" ]; then
  n=$SHARDS
  if [ "$k" -ge "$n" ]; then
    echo "slurm-shards: array task $k is not one of SHARDS=$n (0-$((n - 1)))" >&2
    exit 2
  fi
else
  n=${SLURM_ARRAY_TASK_COUNT:?}
  if [ "${SLURM_ARRAY_TASK_MIN:-0}" -ne 0 ] || [ "${SLURM_ARRAY_TASK_MAX:-0}" -ne $((n - 1)) ]; then
    echo "slurm-shards: the array must be 0-$((n - 1)) without gaps (it is ${SLURM_ARRAY_TASK_MIN}-${SLURM_ARRAY_TASK_MAX}" \
      "of $n tasks); to run some tasks of N shards, set SHARDS=N" >&2
    exit 2
  fi
fi
mkdir -p "$out"
cli=${PAYLOAD_CLI:-payload-cli}
echo "slurm-shards: job ${SLURM_ARRAY_JOB_ID:-?} task $k of $n on $(hostname -s): $cli $* --shard $k/$n" >&2
if [ "${1:-}" = map ]; then  # map refuses a part of another study (its "# study" line)
  if [ -s "$out/part-$k.csv.partial" ]; then
    set -- "$@" --resume "$out/part-$k.csv.partial"
  elif [ -s "$out/part-$k.csv" ]; then
    set -- "$@" --resume "$out/part-$k.csv"
  fi
fi
status=0
"$cli" "$@" --shard "$k/$n" --threads "${SLURM_CPUS_PER_TASK:-1}" --csv "$out/part-$k.csv" --json \
  > "$out/part-$k.json.tmp" || status=$?
mv "$out/part-$k.json.tmp" "$out/part-$k.json"
# 1: the verb ran (a cancelled map, a sweep point without a payload); its part is written.
if [ "$status" -le 1 ]; then exit 0; fi
exit "$status"
