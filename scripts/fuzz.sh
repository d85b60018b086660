#!/usr/bin/env bash
# Builds the libFuzzer targets with clang (PAYLOAD_FUZZ=ON, ASan + UBSan, into build-fuzzclang/)
# and runs each on its seed corpus for RUNS executions (docs/reliability.md, Fuzzing).
#   scripts/fuzz.sh [RUNS] [TARGET...]     RUNS default 1000000; TARGET of urdf project mesh
# New interesting inputs go to build-fuzzclang/corpus/<target>/ (the checked-in seeds are
# not modified); a crash is saved as build-fuzzclang/findings/<target>/crash-*. Needs clang.
set -uo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
runs="${1:-1000000}"
shift || true
targets=("$@")
[ "${#targets[@]}" -gt 0 ] || targets=(urdf project mesh)
build="${PAYLOAD_FUZZ_BUILD:-$here/build-fuzzclang}"
max_time="${PAYLOAD_FUZZ_MAX_TIME:-3600}"  # s per target, a safety net

CC=clang CXX=clang++ cmake -S "$here" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DPAYLOAD_FUZZ=ON -DPAYLOAD_BUILD_TESTS=OFF -DPAYLOAD_BUILD_GUI=OFF -DPAYLOAD_BUILD_BENCH=OFF >/dev/null || exit 1
cmake --build "$build" -j2 --target "${targets[@]/#/fuzz_}" || exit 1

export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:allocator_may_return_null=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
status=0
for t in "${targets[@]}"; do
  work="$build/corpus/$t"
  findings="$build/findings/$t"
  mkdir -p "$work" "$findings"
  dict=()
  [ -f "$here/tests/fuzz/$t.dict" ] && dict=(-dict="$here/tests/fuzz/$t.dict")
  echo "fuzz: $t, $runs runs" >&2
  "$build/bin/fuzz_$t" "$work" "$here/tests/fuzz/corpus/$t" "${dict[@]}" -runs="$runs" \
    -max_total_time="$max_time" -timeout=10 -rss_limit_mb=2048 -max_len=16384 \
    -artifact_prefix="$findings/" -print_final_stats=1 2>&1 | tee "$build/fuzz-$t.log" || status=1
done
exit $status
