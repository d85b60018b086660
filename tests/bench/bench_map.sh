#!/usr/bin/env bash
# Wall times of payload-cli map, serial and on two threads:
#   - the paper's two-link arm (models/twolink), the default 40×40 x–z grid (±2 m around the
#     shoulder: the whole reach), goal varied, start fixed at the project's q0;
#   - the PUMA 560 (models/puma560), a 10×10 vertical plane section through the z axis and the
#     project's goal (radius 0.2–0.8 m, height 0.2–0.9 m), goal varied.
# Each map runs with --threads 1 and --threads 2 under /usr/bin/time; the two CSVs must agree in
# every column but time_s (the script fails otherwise).
# SLURM_SHARDS=N (as root or with sudo) also runs each map as N shards of a Slurm job array on a
# single-node cluster on this machine (scripts/slurm.sh start, stopped at the end;
# scripts/slurm-shards.sbatch, one CPU per task), merges them (payload-cli merge) and checks the
# merged CSV against --threads 1 the same way; its wall time is from sbatch to the last task's end.
#   tests/bench/bench_map.sh [build-dir] [output-dir]
# ONLY=twolink or ONLY=puma560 runs one arm; SERIAL=0 leaves out the --threads 1/2 runs (the
# Slurm CSV is then checked against an earlier run's t1 CSV in output-dir, when there is one).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
build="${1:-$here/build}"
out="${2:-$(mktemp -d)}"
mkdir -p "$out"
cli="$(cd "$build" && pwd)/bin/payload-cli"  # absolute: the Slurm tasks run elsewhere
only="${ONLY:-}"

echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), $(. /etc/os-release && echo "$PRETTY_NAME")"
echo "payload-cli: $("$cli" --version); output in $out"

run() {  # NAME THREADS ARGS...
  local name=$1 threads=$2
  shift 2
  echo "load average before: $(cut -d' ' -f1-3 /proc/loadavg)"
  echo "\$ payload-cli map $* --threads $threads --csv $name-t$threads.csv"
  /usr/bin/time -f "$name --threads $threads: wall %e s, user %U s, sys %S s, max RSS %M KiB" \
    "$cli" map "$@" --threads "$threads" --csv "$out/$name-t$threads.csv" > /dev/null 2> "$out/$name-t$threads.log" ||
    { tail -5 "$out/$name-t$threads.log"; exit 1; }
  tail -1 "$out/$name-t$threads.log"
  grep -m1 'cells (' "$out/$name-t$threads.log"
}

shards="${SLURM_SHARDS:-}"
serial="${SERIAL:-1}"
if [ -n "$shards" ]; then
  slurm_state="$(mktemp -d /tmp/payload-slurm-bench.XXXXXX)"
  trap '"$here/scripts/slurm.sh" stop "$slurm_state"; rm -rf "$slurm_state"' EXIT
  eval "$("$here/scripts/slurm.sh" start "$slurm_state")"
fi

slurm_run() {  # NAME ARGS...: the map as $shards Slurm array tasks, merged
  local name=$1 dir="$out/$1-slurm$shards" job t0 t1 n=0
  shift
  rm -rf "$dir"
  mkdir -p "$dir"
  echo "load average before: $(cut -d' ' -f1-3 /proc/loadavg)"
  echo "\$ sbatch --array=0-$((shards - 1)) scripts/slurm-shards.sbatch parts map $*; payload-cli merge $name-slurm$shards.csv parts/part-*.csv"
  t0=$(date +%s.%N)
  job=$(cd "$dir" && PAYLOAD_CLI="$cli" sbatch --parsable --array=0-$((shards - 1)) -o 'task-%a.out' \
    "$here/scripts/slurm-shards.sbatch" parts map "$@")
  while [ -n "$(squeue -h -j "$job" 2> /dev/null)" ]; do
    n=$((n + 1))
    [ "$n" -lt 28800 ] || { echo "$name: the Slurm job did not end within 2 h"; scancel "$job"; exit 1; }
    sleep 0.25
  done
  t1=$(date +%s.%N)
  "$cli" merge "$out/$name-slurm$shards.csv" "$dir"/parts/part-*.csv 2> "$dir/merge.log" || { cat "$dir/merge.log"; exit 1; }
  echo "$name as $shards Slurm shards: wall $(awk "BEGIN { printf \"%.1f\", $t1 - $t0 }") s (sbatch to the last task's end)"
  for f in "$dir"/parts/part-*.json; do
    python3 -c 'import json, sys; j = json.load(open(sys.argv[1])); \
print("  shard %s/%s: %d cells, %.1f s" % (j["shard"]["index"], j["shard"]["count"], len(j["cells"]), j["time_s"]))' "$f"
  done
  if [ -f "$out/$name-t1.csv" ]; then
    cmp <(cut -d, -f1-10 "$out/$name-t1.csv") <(cut -d, -f1-10 "$out/$name-slurm$shards.csv") ||
      { echo "$name: the merged Slurm shards differ from --threads 1"; exit 1; }
    echo "$name: the merged Slurm shards give the cells of --threads 1"
  fi
}

same() {  # NAME
  cmp <(cut -d, -f1-10 "$out/$1-t1.csv") <(cut -d, -f1-10 "$out/$1-t2.csv") ||
    { echo "$1: --threads 2 differs from --threads 1"; exit 1; }
  echo "$1: --threads 1 and --threads 2 give the same cells"
}

if [ -z "$only" ] || [ "$only" = twolink ]; then
  if [ "$serial" = 1 ]; then
    for t in 1 2; do run twolink-40x40 "$t" "$here/models/twolink/twolink.json" --grid 40x40; done
    same twolink-40x40
  fi
  [ -z "$shards" ] || slurm_run twolink-40x40 "$here/models/twolink/twolink.json" --grid 40x40
fi
if [ -z "$only" ] || [ "$only" = puma560 ]; then
  # The goal's payload point is (0.430, 0.445, 0.572) m: the section holds it and the z axis.
  section=(--origin 0,0,0 --axes 0.430,0.445,0,0,0,1 --extent 0.2:0.8,0.2:0.9)
  if [ "$serial" = 1 ]; then
    for t in 1 2; do run puma560-10x10 "$t" "$here/models/puma560/puma560.json" --grid 10x10 "${section[@]}"; done
    same puma560-10x10
  fi
  [ -z "$shards" ] || slurm_run puma560-10x10 "$here/models/puma560/puma560.json" --grid 10x10 "${section[@]}"
fi
