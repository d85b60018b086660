#!/usr/bin/env bash
# The maximum-payload search on twelve tasks with both rigid-body kernels (solver.dynamics
# "auto" = planar where the arm allows it, "spatial" = always 3-D): mp_max, solves, Newton
# iterations and search time of each. Ten tasks are on the planar two-link arm; threelink
# and puma560 are not planar and serve as controls (both settings run the spatial kernel). The kernels agree to round-off, but the search follows
# the last digits of each solution (docs/reproduction.md, "How firm an mp_max is"), so this
# is the check that a kernel change leaves the answers where they were.
#   tests/bench/kernel_crosscheck.sh [build-dir]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
build="${1:-$here/build}"
two="$here/models/twolink/twolink.json"
three="$here/models/threelink/threelink.json"
puma="$here/models/puma560/puma560.json"
tasks=(
  "$two|"
  "$two|weights.W2=0.005"
  "$two|weights.W2=0.05"
  "$two|weights.W2=0.25"
  "$two|solver.costates=exact"
  "$two|task.tf=0.8"
  "$two|task.tf=1.3"
  "$two|task.q0=[30,-90] task.qf=[90,-30]"
  "$two|task.q0=[-30,60] task.qf=[45,-45]"
  "$two|weights.W1=0.01"
  "$three|"
  "$puma|"
)
printf '%-58s %-8s %9s %6s %6s %9s\n' task kernel mp_max solves newton time_s
for entry in "${tasks[@]}"; do
  project="${entry%%|*}"
  sets=()
  for kv in ${entry#*|}; do sets+=(--set "$kv"); done
  for kernel in auto spatial; do
    # || true: a failed search (exit 1) still prints its JSON; a crash prints none ("no JSON").
    out="$("$build/bin/payload-cli" maxpayload "$project" ${sets[@]+"${sets[@]}"} --set solver.dynamics="$kernel" --json 2>/dev/null || true)"
    /usr/bin/python3 - "$(basename "$project") ${entry#*|}" "$out" <<'PY'
import json, sys
name, text = sys.argv[1], sys.argv[2]
try:
    r = json.loads(text)
except ValueError:
    print(f"{name:58s} (no JSON)")
    sys.exit(0)
mp = r.get('mp_max')
print(f"{name:58s} {r.get('dynamics_kernel', '?'):8s} {mp if mp is not None else float('nan'):9.5f} "
      f"{r['solves']:6d} {r['newton_iterations']:6d} {r['time_s']:9.4f}")
PY
  done
done
