#!/usr/bin/env bash
# The maximum-payload search of payload-cli against the scipy solve_bvp peer, in the same
# run, on the paper's case: each side timed as a whole process (wall clock from exec to
# exit), REPEAT runs each (default 5), alternating; prints every run, the medians and their
# ratio, and the searches' own in-process times (JSON time_s).
#   tests/bench/compare_scipy.sh [build-dir] [extra --set arguments for both, e.g. weights.W2=0.05]
# Two payload-cli rows: the search as the peer runs it (the indirect method's own starts,
# --no-direct-seed) and the default search (failed attempts retried from the direct seed).
# The peer needs python3-scipy (Debian: apt-get install python3-scipy) for /usr/bin/python3.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
build="${1:-$here/build}"
shift || true
repeat="${REPEAT:-5}"
if ! /usr/bin/python3 -c "import scipy" 2>/dev/null; then
  echo "compare_scipy.sh: the peer needs python3-scipy for /usr/bin/python3 (apt-get install python3-scipy)" >&2
  exit 2
fi
w2=0
sets=()
for kv in "$@"; do
  sets+=(--set "$kv")
  case "$kv" in weights.W2=*) w2="${kv#weights.W2=}" ;; esac
done
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
# run NAME K COMMAND...: the JSON on $out/NAME.K.json, the wall time (ns) on $out/NAME.K.wall.
run() {
  local name="$1" k="$2"
  shift 2
  local t0 t1
  t0=$(date +%s%N)
  "$@" > "$out/$name.$k.json" 2>/dev/null || true
  t1=$(date +%s%N)
  echo $((t1 - t0)) > "$out/$name.$k.wall"
}
project="$here/models/twolink/twolink.json"
for ((k = 0; k < repeat; ++k)); do
  run cli "$k" "$build/bin/payload-cli" maxpayload "$project" "${sets[@]}" --no-direct-seed --json
  run peer "$k" /usr/bin/python3 "$here/tests/bench/scipy_maxpayload.py" --json --w2 "$w2" --max-nodes 2000
  run seeded "$k" "$build/bin/payload-cli" maxpayload "$project" "${sets[@]}" --json
done
/usr/bin/python3 - "$out" "$repeat" <<'PY'
import json, statistics, sys
out, k = sys.argv[1], int(sys.argv[2])
def side(name):
    runs = [(json.load(open(f"{out}/{name}.{i}.json")), 1e-9 * int(open(f"{out}/{name}.{i}.wall").read()))
            for i in range(k)]
    return runs, statistics.median(w for _, w in runs), statistics.median(j['time_s'] for j, _ in runs)
peer, peer_wall, peer_own = side('peer')
for name, label in (('cli', 'payload-cli --no-direct-seed'), ('seeded', 'payload-cli (default)')):
    runs, wall, own = side(name)
    j = runs[0][0]
    print(f"{label:29}: mp_max {j['mp_max']:.5f} kg, {j['solves']} solves; whole process median {wall:.4f} s "
          f"(runs " + ", ".join(f"{w:.4f}" for _, w in runs) + f"), in process median {own:.4f} s")
    print(f"{'':29}  ratio to the peer: {peer_wall / wall:.1f}x whole process, {peer_own / own:.1f}x in process")
j = peer[0][0]
print(f"{'scipy peer':29}: mp_max {j['mp_max']:.5f} kg, {j['solves']} solves (scipy {j['scipy_version']}, "
      f"jacobian {j['jacobian']}); whole process median {peer_wall:.4f} s (runs "
      + ", ".join(f"{w:.4f}" for _, w in peer) + f"), in process median {peer_own:.4f} s")
PY
