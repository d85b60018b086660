# Benchmarks: built, never run as pass/fail tests.
find_package(benchmark REQUIRED)

# Dynamics: q̈, its first derivatives and the costate terms per arm (docs/performance.md).
add_executable(bench_dynamics bench_dynamics.cpp)
target_link_libraries(bench_dynamics PRIVATE payload_core benchmark::benchmark payload_warnings)
target_compile_definitions(bench_dynamics PRIVATE PAYLOAD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
