#!/usr/bin/env bash
# Screenshot of the real payload-studio window under Xvfb (needs xvfb, x11-utils, imagemagick):
#   scripts/screenshot.sh OUT.png [payload-studio args...]
# SCREENSHOT_DELAY (s, default 4) is how long the window runs before the picture is taken.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
out="${1:?usage: screenshot.sh OUT.png [payload-studio args]}"
shift
delay="${SCREENSHOT_DELAY:-4}"
xvfb-run -a -s "-screen 0 1600x1000x24" bash -c '
  "$0" "${@:3}" & pid=$!
  sleep "$2"
  id=$(xwininfo -root -tree | awk "/\"Payload Studio [0-9]/ {print \$1; exit}")
  if [ -n "$id" ]; then import -window "$id" "$1"; else import -window root "$1"; fi
  kill $pid
' "$here/build/bin/payload-studio" "$out" "$delay" "$@"
