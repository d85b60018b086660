#!/usr/bin/env bash
# One command: install what is missing, build, and start payload-studio on the embedded
# default case (the paper's two-link arm). Extra arguments go to payload-studio.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$here/scripts/build.sh" default
if [ -z "${DISPLAY:-}" ] && [ -z "${WAYLAND_DISPLAY:-}" ] && [ -z "${QT_QPA_PLATFORM:-}" ]; then
  echo "studio: no display found; starting under a virtual X server (xvfb-run)" >&2
  exec xvfb-run -a -s "-screen 0 1600x1000x24" "$here/build/bin/payload-studio" "$@"
fi
exec "$here/build/bin/payload-studio" "$@"
