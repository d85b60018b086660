#!/bin/sh
# payload-cli map end to end on the two-link arm: --threads 2 writes the file --threads 1 does;
# a run resumed from a cut-off CSV, and a run stopped by SIGINT then resumed, end with the same
# file (every column but time_s, a wall time). Usage: check_map_cli.sh PAYLOAD_CLI PROJECT WORKDIR
set -eu
cli=$(realpath "$1") project=$(realpath "$2") work=$3
mkdir -p "$work"
cd "$work"
rm -f a.csv b.csv c.csv d.csv d.csv.partial
grid="--grid 4x3 --x 0:2.1 --z 0.5:1.5 --set solver.payloadAccuracy=0.05"
strip() { cut -d, -f1-10 "$1"; }

"$cli" map "$project" $grid --threads 1 --csv a.csv > /dev/null 2> a.log
"$cli" map "$project" $grid --threads 2 --csv b.csv > /dev/null 2> b.log
strip a.csv > a.cut
strip b.csv > b.cut
cmp a.cut b.cut || { echo "threads 2 differs from threads 1"; exit 1; }
grep -q ',unreachable,' a.csv || { echo "no unreachable cell in the map"; exit 1; }

# Cut off: the header, three cells, half a line.
head -n 4 a.csv > c.csv
sed -n 5p a.csv | cut -c1-9 | tr -d '\n' >> c.csv
"$cli" map "$project" $grid --resume c.csv --csv c.csv > /dev/null 2> c.log
grep -q "resumed 3 cells from c.csv (its cut-off last line ignored)" c.log || { cat c.log; exit 1; }
strip c.csv > c.cut
cmp a.cut c.cut || { echo "the resumed map differs"; exit 1; }

# Stopped by SIGINT after the first finished cell, then resumed.
"$cli" map "$project" $grid --threads 1 --csv d.csv > /dev/null 2> d.log &
pid=$!
n=0
# Up to 30 s for the first cell: on a loaded machine the process may not even have set its
# SIGINT handler after a few seconds, and a signal then would kill it (exit 130).
while [ "$n" -lt 1500 ] && ! grep -q '^\[' d.log 2>/dev/null; do sleep 0.02; n=$((n + 1)); done
kill -INT "$pid"
status=0
wait "$pid" || status=$?
if [ "$status" -eq 1 ]; then
  grep -q "cancelled: " d.log || { cat d.log; exit 1; }
  [ ! -e d.csv.partial ] || { echo "the journal was left behind"; exit 1; }
elif [ "$status" -ne 0 ]; then
  echo "SIGINT: exit $status"; cat d.log; exit 1
fi
"$cli" map "$project" $grid --resume d.csv --csv d.csv > /dev/null 2> d2.log
strip d.csv > d.cut
cmp a.cut d.cut || { echo "the map stopped and resumed differs"; exit 1; }
echo "map cli ok (SIGINT exit $status)"
