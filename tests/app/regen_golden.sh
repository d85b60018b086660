#!/usr/bin/env bash
# Writes the golden outputs tests/app/expected/*.json anew from a build's payload-cli:
#
#   tests/app/regen_golden.sh [BUILD]      # BUILD: the build folder (default build/)
#
# The cases (name and arguments) are the table in tests/app/test_golden_json.cpp. Review the
# diff it prints before committing: a changed figure there is a changed answer.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
build="${1:-$here/build}"
cmake --build "$build" --target cli_golden_tests payload-cli
mkdir -p "$here/tests/app/expected"
PAYLOAD_GOLDEN_REGENERATE=1 "$build/bin/cli_golden_tests" --gtest_brief=1
git -C "$here" diff --stat -- tests/app/expected
