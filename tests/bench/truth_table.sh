#!/usr/bin/env bash
# The truth table of docs/reproduction.md: for every shipped model (and the paper's arm over
# a sweep of travel times), the maximum payload by the indirect method with the paper's and
# with the exact costate equations, each without the direct-seeded start ("before":
# --no-direct-seed, the indirect method's own starts only) and with it and --certify
# ("after": search_end certified against the direct limit), and the direct limit itself.
#   tests/bench/truth_table.sh [build-dir] > table.md      (progress on stderr)
# Each command is printed (stderr) as it runs. Times are wall seconds of the search
# (JSON time_s; the direct limit of --certify not included, its own column).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
build="${1:-$here/build}"
cli="$build/bin/payload-cli"
two="models/twolink/twolink.json"
cases=(
  "$two|task.tf=0.8"
  "$two|task.tf=0.9"
  "$two|task.tf=1.0"
  "$two|task.tf=1.1"
  "$two|task.tf=1.2"
  "$two|task.tf=1.3"
  "$two|task.tf=1.4"
  "$two|task.tf=1.5"
  "$two|task.tf=3"
  "models/threelink/threelink.json|"
  "models/puma560/puma560.json|"
  "models/puma560/puma560.json|task.tf=2"
)
for extra in models/ur5/ur5.json models/panda/panda.json; do
  [[ -f "$here/$extra" ]] && cases+=("$extra|")
done

run() {  # run NAME ARGS... : the JSON of one payload-cli call, "{}" if it printed none
  local out
  echo "+ payload-cli $*" >&2
  # || true: a failed search (exit 1) still prints its JSON.
  out="$(cd "$here" && timeout 1800 "$cli" "$@" --json 2>/dev/null || true)"
  [[ -n "$out" ]] && echo "$out" || echo "{}"
}

echo "| case | costates | before: mp_max (kg), status, solves, time (s) | after: mp_max (kg), search_end, solves, seeded retries (accepted), time (s), replay (rad, rad/s), amplification | direct mp_limit (kg), status, time (s) |"
echo "|---|---|---|---|---|"
for entry in "${cases[@]}"; do
  project="${entry%%|*}"
  sets=()
  for kv in ${entry#*|}; do sets+=(--set "$kv"); done
  name="$(basename "$project" .json) ${entry#*|}"
  for costates in paper exact; do
    before="$(run maxpayload "$project" ${sets[@]+"${sets[@]}"} --set solver.costates="\"$costates\"" --no-direct-seed)"
    after="$(run maxpayload "$project" ${sets[@]+"${sets[@]}"} --set solver.costates="\"$costates\"" --certify)"
    # No payload found, so no --certify: the direct limit on its own (40 intervals doubled, 120 s).
    if ! grep -q '"mp_limit":[0-9]' <<<"$after"; then
      limit="$(run limit "$project" ${sets[@]+"${sets[@]}"} --no-warm --intervals 40 --set solver.searchTimeCap=120)"
      after="$(/usr/bin/python3 -c 'import json,sys; a=json.loads(sys.argv[1]); l=json.loads(sys.argv[2]); a.update({"mp_limit": l.get("mp_limit"), "limit_status": l.get("status"), "limit_time_s": l.get("time_s")}); print(json.dumps(a))' "$after" "$limit")"
    fi
    /usr/bin/python3 - "$name" "$costates" "$before" "$after" <<'PY'
import json, sys
name, costates, before, after = sys.argv[1], sys.argv[2], json.loads(sys.argv[3]), json.loads(sys.argv[4])
def kg(v): return "—" if v is None else "%.3f" % v
def s(v): return "—" if v is None else "%.2f" % v
b = "%s, %s, %s, %s" % (kg(before.get("mp_max")), before.get("status", "no JSON"), before.get("solves", "—"), s(before.get("time_s")))
amp = (after.get("replay") or {}).get("open_loop_amplification")
a = "%s, **%s**, %s, %s (%s), %s, %s, %s" % (kg(after.get("mp_max")), after.get("search_end") or after.get("status", "no JSON"),
    after.get("solves", "—"), after.get("seeded_retries", "—"), after.get("seeded_accepted", "—"), s(after.get("time_s")),
    "—" if after.get("replay_max_deviation") is None else "%.2g" % after["replay_max_deviation"],
    "—" if amp is None else "%.2g" % amp)
l = "%s, %s, %s" % (kg(after.get("mp_limit")), after.get("limit_status", "—"), s(after.get("limit_time_s")))
print("| %s | %s | %s | %s | %s |" % (name, costates, b, a, l))
sys.stdout.flush()
PY
  done
done
