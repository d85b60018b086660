# No lost work (docs/reliability.md): the autosave and kill -9 recovery, driven through a child
# process that runs the real MainWindow and Autosave.
add_executable(recovery_child recovery_child.cpp)
target_link_libraries(recovery_child PRIVATE payload_studio_app payload_warnings)
target_include_directories(recovery_child PRIVATE ${PROJECT_SOURCE_DIR})

find_package(Qt6 REQUIRED COMPONENTS Core)
add_executable(studio_recovery_tests test_recovery.cpp)
find_package(nlohmann_json 3.10 REQUIRED)
target_link_libraries(studio_recovery_tests PRIVATE payload_core nlohmann_json::nlohmann_json Qt6::Core GTest::gtest_main payload_warnings)
target_include_directories(studio_recovery_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(studio_recovery_tests PRIVATE PAYLOAD_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           RECOVERY_CHILD="$<TARGET_FILE:recovery_child>")
add_dependencies(studio_recovery_tests recovery_child)
# The child closes its window after an edit: Quit asks about unsaved changes, answered here
# without the box (the child inherits this test's environment; it sets the platform itself).
gtest_discover_tests(studio_recovery_tests DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS widgets ENVIRONMENT "PAYLOAD_UNSAVED_CHOICE=discard")
