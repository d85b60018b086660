#!/usr/bin/env bash
# Installs what is missing, then configures and builds a CMake preset (default: "default").
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
preset="${1:-default}"
"$here/scripts/deps.sh"
cd "$here"
cmake --preset "$preset"
cmake --build --preset "$preset"
