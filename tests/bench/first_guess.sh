#!/usr/bin/env bash
# The exact-costate search with and without its first guess from the direct limit, per project:
# mp_max, search_end, solves and the search's time, and the direct limit for comparison.
#
#   tests/bench/first_guess.sh [BUILD] [PROJECT...]
#
# BUILD: the build folder (default build/); PROJECTs default to the shipped two- and three-link,
# PUMA 560 and Panda projects and the six-joint cross-check arm of tests/core/data/arms.
# Prints one Markdown row per project. The direct limit is `payload-cli limit PROJECT --json`
# (defaults; capped at LIMIT_S seconds, default 300).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
build="${1:-$here/build}"
shift || true
cli="$build/bin/payload-cli"
limit_s="${LIMIT_S:-300}"
projects=("$@")
if [ "${#projects[@]}" -eq 0 ]; then
  projects=(models/twolink/twolink.json models/threelink/threelink.json models/puma560/puma560.json
            models/panda/panda.json tests/core/data/arms/six_dof_gripper.json)
fi
cd "$here"
summary() {  # JSON on stdin: "mp_max, end, solves, time"
  /usr/bin/python3 -c '
import json, sys
d = json.load(sys.stdin)
mp = d.get("mp_max")
print("%s, %s, %d, %.2f s" % ("%.3f" % mp if mp is not None else "none", d.get("search_end"), d["solves"], d["time_s"]))'
}
echo "| project | --no-first-guess: mp_max (kg), end, solves, time | default: mp_max (kg), end, solves, time | direct limit (kg), status |"
echo "|---|---|---|---|"
for p in "${projects[@]}"; do
  exact=(--set 'solver.costates="exact"' --json)
  before=$( ("$cli" maxpayload "$p" "${exact[@]}" --no-first-guess 2> /dev/null || true) | summary || echo "failed")
  after=$( ("$cli" maxpayload "$p" "${exact[@]}" 2> /dev/null || true) | summary || echo "failed")
  # limit exits 1 when its refinement did not converge: its JSON still says where it stopped.
  limit=$( (timeout "$limit_s" "$cli" limit "$p" --json 2> /dev/null || true) |
          /usr/bin/python3 -c 'import json, sys; d = json.load(sys.stdin); print("%.3f, %s" % (d["mp_limit"], d["status"]))' 2> /dev/null ||
          echo "not run to the end")
  echo "| $p | $before | $after | $limit |"
done
