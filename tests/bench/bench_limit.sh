#!/usr/bin/env bash
# Wall time of payload-cli limit (the direct limit, cold start) on the shipped models, with the
# figures docs/performance.md quotes: mp_limit, intervals, IPOPT iterations, the error
# estimate and the open-loop replay's deviation; the load average before each run.
#   tests/bench/bench_limit.sh [build-dir] [output-dir]
# MODELS="twolink/twolink puma560/puma560" picks the projects (default: all six);
# OTHER=path/to/payload-cli also runs that build, alternating with this one (before/after);
# CAP=seconds caps each run (default 300; a capped run prints "> CAP s").
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
build="${1:-$here/build}"
out="${2:-$(mktemp -d)}"
mkdir -p "$out"
models="${MODELS:-twolink/twolink threelink/threelink puma560/puma560 ur5/ur5 ur5/ur5-drives panda/panda}"
cap="${CAP:-300}"
clis=("$build/bin/payload-cli")
[ -n "${OTHER:-}" ] && clis=("$OTHER" "${clis[@]}")

echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), $(. /etc/os-release && echo "$PRETTY_NAME")"
echo "output in $out"
for m in $models; do
  for k in "${!clis[@]}"; do
    cli="${clis[$k]}"
    name="$(basename "$m")-$k"
    load="$(cut -d' ' -f1 /proc/loadavg)"
    if timeout "$cap" /usr/bin/time -o "$out/$name.time" -f "%e" "$cli" limit "$here/models/$m.json" --no-warm --json \
      > "$out/$name.json" 2> "$out/$name.log"; then :; fi
    if [ ! -s "$out/$name.json" ]; then
      echo "$m [$cli] load $load: > $cap s (or failed: $out/$name.log)"
      continue
    fi
    python3 - "$out/$name.json" "$(tail -n1 "$out/$name.time" 2>/dev/null || echo "?")" "$m" "$cli" "$load" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
wall, m, cli, load = sys.argv[2:6]
est = j.get("error_estimate_kg")
rep = j.get("replay", {})
print(f"{m} [{cli}] load {load}: {j['status']}, mp_limit {j['mp_limit']:.5f} kg, {j['intervals']} intervals, "
      f"{j['iterations']} iterations, wall {wall} s"
      + (f", estimate {est:.3g} kg" if est is not None else "")
      + (f", replay {rep.get('max_deviation_q_rad'):.2g} rad, {rep.get('max_deviation_qd_rad_s'):.2g} rad/s"
         if rep.get("ok") else ""))
PY
  done
done
