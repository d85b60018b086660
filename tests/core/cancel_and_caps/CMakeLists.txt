# Cancellation and caps (docs/reliability.md, "Cancellation and caps"), across the solvers of
# core/bvp, core/ocp and core/direct as a project's settings drive them: the cancellation
# latency of every phase, the caps of the solver settings, non-finite values. Labels: core, and
# threads (these tests cancel from a second thread; the tsan preset runs that label). The
# executable is core_fault_tests (docs/reliability.md runs it by that name).
add_executable(core_fault_tests test_cancel_latency.cpp test_caps.cpp)
target_link_libraries(core_fault_tests PRIVATE payload_core GTest::gtest_main payload_warnings)
target_compile_definitions(core_fault_tests PRIVATE PAYLOAD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(core_fault_tests PRIVATE ${PROJECT_SOURCE_DIR})
gtest_discover_tests(core_fault_tests PROPERTIES LABELS core DISCOVERY_TIMEOUT 60)
# The second label for every test of this directory (gtest_discover_tests writes a label list
# unquoted into set_tests_properties, where it splits, and keeps only the first label).
set_property(DIRECTORY APPEND PROPERTY LABELS threads)
# Under a sanitizer everything runs slower (ASan ≈ 2–3×, TSan ≈ 5–15×): the 50 ms
# cancellation bound is scaled by this factor there.
if(PAYLOAD_SANITIZE MATCHES "thread")
  target_compile_definitions(core_fault_tests PRIVATE PAYLOAD_TIME_FACTOR=10)
elseif(PAYLOAD_SANITIZE)
  target_compile_definitions(core_fault_tests PRIVATE PAYLOAD_TIME_FACTOR=4)
endif()
