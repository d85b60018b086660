find_package(GTest REQUIRED)
include(GoogleTest)

# payload_add_gtest(NAME LABEL sources...): one GoogleTest executable, tests discovered by ctest.
function(payload_add_gtest name label)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE payload_core GTest::gtest_main payload_warnings)
  target_compile_definitions(${name} PRIVATE PAYLOAD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(core)
add_subdirectory(app)
if(PAYLOAD_BUILD_GUI)
  add_subdirectory(widgets)
endif()
if(PAYLOAD_BUILD_BENCH)
  add_subdirectory(bench)
endif()
