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
# The CSV test compares with payload-cli's own output.
target_compile_definitions(studio_search PRIVATE PAYLOAD_CLI="$<TARGET_FILE:payload-cli>")
add_dependencies(studio_search payload-cli)
payload_add_qtest(studio_extras test_studio_extras.cpp)
# The trade-off explorer (issue 7): sweep panel against core's search, cancel, click, limit overlay.
payload_add_qtest(studio_sweep test_studio_sweep.cpp)
set_tests_properties(widgets.studio_sweep PROPERTIES TIMEOUT 600)
