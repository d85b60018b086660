#!/bin/sh
# map/sweep --shard K/N and payload-cli merge without Slurm: shards 0/3, 1/3, 2/3 merged give the
# unsharded run's files byte for byte (--no-times; CSV and JSON, map and sweep; without
# --no-times every column but time_s); a shard resumes from its own CSV or the whole map's; a
# missing shard, a missing cell, a cell or row given twice, a part of another study and a
# forgotten OUT are refused with exit 2 and a message.
#   check_shard_merge.sh PAYLOAD_CLI PROJECT WORKDIR
set -eu
cli=$(realpath "$1") project=$(realpath "$2") work=$3
rm -rf "$work"
mkdir -p "$work"
cd "$work"
map="--grid 4x3 --x 0:2.1 --z 0.5:1.5 --set solver.payloadAccuracy=0.05"
sweep="--param weights.W2 --values 0,0.05 --costates paper,exact"
fail() { echo "$*"; exit 1; }
# refused EXPECTED-MESSAGE ARGS...: merge exits 2 and says EXPECTED-MESSAGE (a grep pattern).
refused() {
  pattern=$1
  shift
  status=0
  "$cli" merge "$@" > refused.out 2> refused.err || status=$?
  [ "$status" -eq 2 ] || fail "merge $*: exit $status, not 2"
  grep -q -- "$pattern" refused.err || fail "merge $*: '$(cat refused.err)' does not say '$pattern'"
}

# The whole studies, then their shards (one thread each: the whole ran on two).
"$cli" map "$project" $map --no-times --threads 2 --csv map.csv --json > map.json 2> map.log
"$cli" sweep "$project" $sweep --no-times --threads 2 --csv sweep.csv --json > sweep.json 2> sweep.log
for k in 0 1 2; do
  "$cli" map "$project" $map --no-times --threads 1 --shard "$k/3" --csv "m$k.csv" --json > "m$k.json" 2> "m$k.log"
  "$cli" sweep "$project" $sweep --no-times --threads 1 --shard "$k/3" --csv "s$k.csv" --json > "s$k.json" 2> "s$k.log"
done
# Shard 1/3 of the 12-cell map holds cells 1, 4, 7, 10; of the 4-point sweep, point 1.
[ "$(grep -v '^#' m1.csv | tail -n +2 | cut -d, -f1 | tr '\n' ' ')" = "1 4 7 10 " ] || fail "shard 1/3's cells: $(cat m1.csv)"
[ "$(grep -c '^"' s1.csv)" -eq 1 ] || fail "shard 1/3 of the sweep: $(cat s1.csv)"

"$cli" merge map-merged.csv m2.csv m0.csv m1.csv 2> merge.log
"$cli" merge --json m1.json m2.json m0.json > map-merged.json 2>> merge.log
"$cli" merge sweep-merged.csv s0.csv s1.csv s2.csv 2>> merge.log
"$cli" merge --json s0.json s1.json s2.json > sweep-merged.json 2>> merge.log
for f in map.csv map.json sweep.csv sweep.json; do
  base=${f%.*} ext=${f##*.}
  cmp "$f" "$base-merged.$ext" || fail "merged $f differs from the unsharded run"
done
grep -q ',unreachable,' map.csv || fail "no unreachable cell in the map"

# A shard resumes from its own CSV (its '# shard'/'# study' trailer skipped) or from the whole
# map's (the other shards' cells left out): nothing left to solve, the same file.
"$cli" map "$project" $map --no-times --shard 1/3 --resume m1.csv --csv r1.csv > /dev/null 2> r1.log
grep -q "resumed 4 cells from m1.csv" r1.log || fail "resume from a shard's CSV: $(cat r1.log)"
"$cli" map "$project" $map --no-times --shard 1/3 --resume map.csv --csv r2.csv > /dev/null 2> r2.log
grep -q "resumed 4 cells from map.csv" r2.log || fail "resume a shard from the whole map: $(cat r2.log)"
cmp r1.csv m1.csv && cmp r2.csv m1.csv || fail "a resumed shard differs from the shard"
# ... but not into another study (here another --set): its '# study' line says so.
status=0
"$cli" map "$project" $map --set task.tf=1.1 --no-times --shard 1/3 --resume m1.csv --csv r3.csv > /dev/null 2> r3.log ||
  status=$?
[ "$status" -eq 2 ] && grep -q 'm1.csv: the cells of another study (its "project" differs' r3.log ||
  fail "a shard resumed into another study: exit $status, $(cat r3.log)"

# With times: every column but time_s (the 11th) as the unsharded run's.
for k in 0 1 2; do
  "$cli" map "$project" $map --threads 1 --shard "$k/3" --csv "t$k.csv" > /dev/null 2> "t$k.log"
done
"$cli" merge timed.csv t0.csv t1.csv t2.csv 2>> merge.log
cut -d, -f1-10 timed.csv > timed.cut
cut -d, -f1-10 map.csv > map.cut
cmp timed.cut map.cut || fail "merged timed map differs from the unsharded run"
[ "$(cut -d, -f11 timed.csv | grep -c '^[0-9]')" -gt 0 ] || fail "the timed parts have no times"

# Refused: missing shard; a part short of a cell; a cell twice; a sweep row twice; another study;
# the output name forgotten (the first part would be overwritten); a shard given twice.
refused "no part of shard 1/3" out.csv m0.csv m2.csv
grep -v '^4,' m1.csv > short.csv
refused "shard 1/3 lacks cell 4 (resume that shard with --resume)" out.csv m0.csv short.csv m2.csv
{ head -n 2 m1.csv; tail -n +2 m1.csv; } > twice.csv
refused "cell 1 is given twice: twice.csv line 2 and twice.csv line 3" out.csv m0.csv twice.csv m2.csv
{ head -n 2 s0.csv; tail -n +2 s0.csv; } > srow.csv
refused "srow.csv: 3 rows, but shard 0/3 of this 4-point sweep has 2 points" out.csv srow.csv s1.csv s2.csv
"$cli" map "$project" --grid 4x3 --x 0:2 --z 0.5:1.5 --set solver.payloadAccuracy=0.05 --no-times --shard 1/3 \
  --csv other.csv > /dev/null 2> other.log
refused "other.csv is a part of another study than m0.csv (its \"grid\" differs)" out.csv m0.csv other.csv m2.csv
refused "m0.csv is a shard's output, not overwritten" m0.csv m1.csv m2.csv
refused "m1.json and m1.json are both shard 1/3" --json m0.json m1.json m1.json m2.json
refused "sweep-merged.csv: no '# shard K/N' and '# study' lines" out.csv sweep-merged.csv
[ ! -e out.csv ] || fail "a refused merge wrote out.csv"
echo "shard merge ok"
