find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(core_tests
  core/test_planar_two_link.cpp
)
target_link_libraries(core_tests PRIVATE payload_core GTest::gtest_main payload_warnings)
gtest_discover_tests(core_tests PROPERTIES LABELS core DISCOVERY_TIMEOUT 60)

# CLI end to end
add_test(NAME cli.version COMMAND payload-cli --version)
set_tests_properties(cli.version PROPERTIES LABELS app PASS_REGULAR_EXPRESSION "^payload-cli ${PROJECT_VERSION}")
add_test(NAME cli.help COMMAND payload-cli --help)
set_tests_properties(cli.help PROPERTIES LABELS app PASS_REGULAR_EXPRESSION "Usage: payload-cli")
add_test(NAME cli.unknown_command COMMAND payload-cli frobnicate)
set_tests_properties(cli.unknown_command PROPERTIES LABELS app WILL_FAIL TRUE)

if(PAYLOAD_BUILD_GUI)
  find_package(Qt6 REQUIRED COMPONENTS Test)
  add_executable(widgets_main_window_test widgets/test_main_window.cpp)
  set_target_properties(widgets_main_window_test PROPERTIES AUTOMOC ON)
  target_link_libraries(widgets_main_window_test PRIVATE payload_studio_app Qt6::Test payload_warnings)
  add_test(NAME widgets.main_window COMMAND widgets_main_window_test)
  set_tests_properties(widgets.main_window PROPERTIES LABELS widgets ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
endif()
