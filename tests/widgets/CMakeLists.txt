find_package(Qt6 REQUIRED COMPONENTS Test)

# payload_add_qtest(NAME source): one QtTest executable run offscreen.
function(payload_add_qtest name source)
  add_executable(${name} ${source})
  set_target_properties(${name} PROPERTIES AUTOMOC ON)
  target_link_libraries(${name} PRIVATE payload_studio_app Qt6::Test payload_warnings)
  target_compile_definitions(${name} PRIVATE PAYLOAD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_test(NAME widgets.${name} COMMAND ${name})
  set_tests_properties(widgets.${name} PROPERTIES LABELS widgets ENVIRONMENT "QT_QPA_PLATFORM=offscreen" TIMEOUT 120)
endfunction()

payload_add_qtest(studio_window test_studio_window.cpp)
payload_add_qtest(studio_search test_studio_search.cpp)
# Its cancel-latency bound is scaled under a sanitizer, as core_fault_tests' are (ASan ≈ 2–3×,
# TSan ≈ 5–15× slower; under TSan 100 ms was exceeded with the machine loaded: 132–151 ms).
# On the TSan-built Qt of the tsan preset, Qt's own code on both threads (queued signals, the
# event loop, the painting the UI thread does before it takes the result) is instrumented too:
# 451–1043 ms measured against 39 ms on the system's Qt, the same build-tsan binary
# (docs/reliability.md), hence 30 there.
if(PAYLOAD_SANITIZE MATCHES "thread")
  target_compile_definitions(studio_search PRIVATE PAYLOAD_TIME_FACTOR=30)
elseif(PAYLOAD_SANITIZE)
  target_compile_definitions(studio_search PRIVATE PAYLOAD_TIME_FACTOR=4)
endif()
# The CSV test compares with payload-cli's own output.
target_compile_definitions(studio_search PRIVATE PAYLOAD_CLI="$<TARGET_FILE:payload-cli>")
add_dependencies(studio_search payload-cli)
payload_add_qtest(studio_extras test_studio_extras.cpp)
# The trade-off explorer: sweep panel against core's search, cancel, click, limit overlay.
payload_add_qtest(studio_sweep test_studio_sweep.cpp)
set_tests_properties(widgets.studio_sweep PROPERTIES TIMEOUT 600)
# The payload-map dock: its values against core's map, its CSV against payload-cli map's,
# the click that loads a cell's task, cancel (bounded, scaled under a sanitizer as above).
payload_add_qtest(studio_map test_studio_map.cpp)
if(PAYLOAD_SANITIZE MATCHES "thread")
  target_compile_definitions(studio_map PRIVATE PAYLOAD_TIME_FACTOR=30)
elseif(PAYLOAD_SANITIZE)
  target_compile_definitions(studio_map PRIVATE PAYLOAD_TIME_FACTOR=4)
endif()
target_compile_definitions(studio_map PRIVATE PAYLOAD_CLI="$<TARGET_FILE:payload-cli>")
add_dependencies(studio_map payload-cli)
# Real robot descriptions: the tip choice, locked joints, the constraint boxes, the
# joint-angle plot and the limit violations on the plots and in the status bar.
payload_add_qtest(studio_limits test_studio_limits.cpp)
# The session and the plots: unsaved-changes prompt and mark, the H axis,
# legend toggles across solves, the export file name, the plots with no solution.
payload_add_qtest(studio_session test_studio_session.cpp)
# The classroom and the desk: the window on a 1280×800 screen (its own main makes the
# offscreen screen that size), presentation mode, playback keys, run labels, overlays, the
# panel's layout, the direct limit's progress and cancel, status lines.
payload_add_qtest(studio_classroom test_studio_classroom.cpp)
set_tests_properties(widgets.studio_classroom PROPERTIES TIMEOUT 600)
# The same screen at 125 %: 1024×640 logical pixels.
add_test(NAME widgets.studio_classroom_scaled
         COMMAND studio_classroom windowFitsTheScreen titlesAreNotClipped presentationModeEnlargesFontsAndLines)
set_tests_properties(widgets.studio_classroom_scaled PROPERTIES LABELS widgets TIMEOUT 120
                     ENVIRONMENT "QT_QPA_PLATFORM=offscreen;PAYLOAD_TEST_SCALE=1.25")
# Both write the same settings (window size, presentation mode): never at the same time.
set_tests_properties(widgets.studio_classroom widgets.studio_classroom_scaled PROPERTIES RESOURCE_LOCK classroom_settings)

# The ThreadSanitizer canary (tsan preset only): a race planted in the worker-thread pattern
# of SolverWorker (a plain member written after a queued emit, read by the UI thread's slot).
# It passes only when TSan, with tests/tsan.supp in effect, reports that race in its own
# source: proof that the suppressions and annotations do not hide races of ours.
if(PAYLOAD_SANITIZE MATCHES "thread")
  add_executable(tsan_canary tsan_canary.cpp)
  set_target_properties(tsan_canary PROPERTIES AUTOMOC ON)
  target_link_libraries(tsan_canary PRIVATE Qt6::Core payload_warnings)
  add_test(NAME widgets.tsan_canary COMMAND tsan_canary)
  # The suppressions set here, not only by the tsan test preset: the canary must prove them
  # in effect however it is run (and a log_path would take the report out of its output).
  set_tests_properties(widgets.tsan_canary PROPERTIES LABELS widgets TIMEOUT 60
                       ENVIRONMENT "TSAN_OPTIONS=second_deadlock_stack=1 history_size=4 suppressions=${PROJECT_SOURCE_DIR}/tests/tsan.supp"
                       PASS_REGULAR_EXPRESSION "SUMMARY: ThreadSanitizer: data race [^\n]*tests/widgets/tsan_canary\\.cpp")
endif()
