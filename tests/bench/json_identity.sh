#!/usr/bin/env bash
# Two builds of payload-cli give the same answers: `solve --json` and `maxpayload --json` on
# every shipped project (models/*/*.json), compared key by key with the wall-time fields
# (time_s, limit_time_s, any key ending in _time_s) removed, plus the exit codes.
#
#   tests/bench/json_identity.sh OLD NEW [OUTPUT-DIR]
#   tests/bench/json_identity.sh --record BIN DIR     # keep one build's outputs for later
#
# OLD and NEW are payload-cli executables or folders written by --record. Prints one line per
# run (same / DIFFERS with the first differing key) and exits 1 when anything differs.
# Projects whose search takes more than about 20 s with the direct-seeded start (the Panda,
# UR5 projects) run with --no-direct-seed; SLOW_SEED= (empty) lists none, SLOW_SEED="a b"
# names others by file stem. Each run is capped at LIMIT_S seconds (default 300).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
slow="${SLOW_SEED-panda panda-drives ur5 ur5-drives}"
limit="${LIMIT_S:-300}"

projects() { ls "$here"/models/*/*.json; }

argsFor() {  # VERB STEM: extra flags of one run
  local verb=$1 stem=$2
  if [[ $verb == maxpayload && " $slow " == *" $stem "* ]]; then echo "--no-direct-seed"; fi
}

record() {  # BIN DIR: every run's stdout and exit code into DIR
  local bin=$1 dir=$2
  mkdir -p "$dir"
  "$bin" --version > "$dir/version.txt"
  for project in $(projects); do
    local stem rc
    stem="$(basename "$project" .json)"
    for verb in solve maxpayload; do
      rc=0
      # shellcheck disable=SC2046
      timeout "$limit" "$bin" "$verb" "$project" --json $(argsFor "$verb" "$stem") \
        > "$dir/$stem.$verb.json" 2> "$dir/$stem.$verb.log" || rc=$?
      echo "$rc" > "$dir/$stem.$verb.rc"
    done
  done
}

outputsOf() {  # BIN-OR-DIR SCRATCH: prints the folder holding the outputs
  if [[ -d $1 ]]; then echo "$1"; else record "$1" "$2" >&2; echo "$2"; fi
}

if [[ ${1:-} == --record ]]; then
  [[ $# -eq 3 ]] || { echo "usage: $0 --record BIN DIR" >&2; exit 2; }
  record "$2" "$3"
  exit 0
fi
[[ $# -ge 2 ]] || { echo "usage: $0 OLD NEW [OUTPUT-DIR]" >&2; exit 2; }
out="${3:-$(mktemp -d)}"
old="$(outputsOf "$1" "$out/old")"
new="$(outputsOf "$2" "$out/new")"
echo "old: $(cat "$old/version.txt") ($1)"
echo "new: $(cat "$new/version.txt") ($2)"

status=0
for project in $(projects); do
  stem="$(basename "$project" .json)"
  for verb in solve maxpayload; do
    name="$stem.$verb"
    line="$(python3 - "$old/$name" "$new/$name" <<'PY'
import json, sys

def load(prefix):
    rc = open(prefix + ".rc").read().strip()
    try:
        doc = json.load(open(prefix + ".json"))
    except (OSError, ValueError):
        doc = None  # no JSON (bad input, crash): compared as such
    return rc, doc

def timeless(v):
    # Wall times differ from run to run; everything else must not.
    if isinstance(v, dict):
        return {k: timeless(x) for k, x in v.items()
                if not (k == "time_s" or k.endswith("_time_s"))}
    if isinstance(v, list):
        return [timeless(x) for x in v]
    return v

def first_difference(a, b, path=""):
    if type(a) is not type(b):
        return path or "(document)"
    if isinstance(a, dict):
        for k in sorted(set(a) | set(b)):
            if k not in a or k not in b:
                return f"{path}.{k} (present in one only)"
            d = first_difference(a[k], b[k], f"{path}.{k}")
            if d:
                return d
        return None
    if isinstance(a, list):
        if len(a) != len(b):
            return f"{path} (length {len(a)} vs {len(b)})"
        for i, (x, y) in enumerate(zip(a, b)):
            d = first_difference(x, y, f"{path}[{i}]")
            if d:
                return d
        return None
    return None if a == b else f"{path}: {a!r} vs {b!r}"

(rc_a, a), (rc_b, b) = load(sys.argv[1]), load(sys.argv[2])
a, b = timeless(a), timeless(b)
if rc_a != rc_b:
    print(f"DIFFERS exit code {rc_a} vs {rc_b}")
elif a != b:
    print("DIFFERS " + (first_difference(a, b) or "?"))
else:
    mp = a.get("mp_max", a.get("mp")) if isinstance(a, dict) else None
    print(f"same (exit {rc_a}" + (f", mp {mp}" if mp is not None else "") + ")")
PY
)"
    printf '%-28s %s\n' "$name" "$line"
    [[ $line == same* ]] || status=1
  done
done
exit $status
