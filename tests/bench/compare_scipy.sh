#!/usr/bin/env bash
# The maximum-payload search of payload-cli against the scipy solve_bvp peer, in the same
# run, on the paper's case: prints both times and their ratio.
#   tests/bench/compare_scipy.sh [build-dir] [extra --set arguments for both, e.g. weights.W2=0.05]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
build="${1:-$here/build}"
shift || true
w2=0
sets=()
for kv in "$@"; do
  sets+=(--set "$kv")
  case "$kv" in weights.W2=*) w2="${kv#weights.W2=}" ;; esac
done
cli_json=$("$build/bin/payload-cli" maxpayload "$here/models/twolink/twolink.json" "${sets[@]}" --json 2>/dev/null)
peer_json=$(/usr/bin/python3 "$here/tests/bench/scipy_maxpayload.py" --json --w2 "$w2" --max-nodes 2000 2>/dev/null)
/usr/bin/python3 - "$cli_json" "$peer_json" <<'PY'
import json, sys
cli, peer = json.loads(sys.argv[1]), json.loads(sys.argv[2])
print(f"payload-cli : mp_max {cli['mp_max']:.5f} kg in {cli['time_s']:.4f} s ({cli['solves']} solves)")
print(f"scipy peer  : mp_max {peer['mp_max']:.5f} kg in {peer['time_s']:.4f} s ({peer['solves']} solves, scipy {peer['scipy_version']}, jacobian {peer['jacobian']})")
print(f"ratio       : {peer['time_s'] / cli['time_s']:.1f}x")
PY
