#!/usr/bin/env bash
# One command: install what is missing, build, and run the whole test suite headlessly
# through ctest. Exits non-zero on any failure. `scripts/test.sh asan` does the same in the
# AddressSanitizer + UndefinedBehaviorSanitizer build (build-asan/); `scripts/test.sh tsan`
# in the ThreadSanitizer build (build-tsan/), on the TSan-built Qt of scripts/qt-tsan.sh.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
preset="${1:-default}"
shift || true
"$here/scripts/build.sh" "$preset"
if [ "$preset" = tsan ] && ! "$here/scripts/qt-tsan.sh" --check; then
  echo "test.sh: the GUI tests run on the system's Qt, and TSan reports races inside Qt it" \
       "cannot see the locks of (docs/reliability.md)" >&2
fi
cd "$here"
export QT_QPA_PLATFORM=offscreen
ctest --preset "$preset" -j"$(nproc 2>/dev/null || echo 2)" "$@"
