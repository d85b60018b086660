# Benchmarks: built, never run as pass/fail tests.
find_package(benchmark REQUIRED)
