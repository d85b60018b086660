#!/usr/bin/env bash
# One command: install what is missing, build, and run the whole test suite headlessly
# through ctest. Exits non-zero on any failure. `scripts/test.sh asan` does the same in the
# AddressSanitizer + UndefinedBehaviorSanitizer build (build-asan/).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
preset="${1:-default}"
shift || true
"$here/scripts/build.sh" "$preset"
cd "$here"
export QT_QPA_PLATFORM=offscreen
ctest --preset "$preset" -j"$(nproc 2>/dev/null || echo 2)" "$@"
