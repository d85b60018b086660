find_package(Qt6 REQUIRED COMPONENTS Test)

# payload_add_qtest(NAME source): one QtTest executable run offscreen.
function(payload_add_qtest name source)
  add_executable(${name} ${source})
  set_target_properties(${name} PROPERTIES AUTOMOC ON)
  target_link_libraries(${name} PRIVATE payload_studio_app Qt6::Test payload_warnings)
  target_compile_definitions(${name} PRIVATE PAYLOAD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_test(NAME widgets.${name} COMMAND ${name})
  set_tests_properties(widgets.${name} PROPERTIES LABELS widgets ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
endfunction()


