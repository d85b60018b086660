# payload-cli (headless) and payload-studio (GUI). Thin: wiring only.
add_executable(payload-cli cli_main.cpp cli/Commands.cpp cli/ModelCommand.cpp)
target_link_libraries(payload-cli PRIVATE payload_core payload_warnings)

if(PAYLOAD_BUILD_GUI)
  # The window as a library so the QtTests drive the same code the executable runs.
  add_library(payload_studio_app STATIC MainWindow.cpp)
  set_target_properties(payload_studio_app PROPERTIES AUTOMOC ON)
  target_link_libraries(payload_studio_app PUBLIC payload_widgets PRIVATE payload_warnings)

  add_executable(payload-studio studio_main.cpp)
  target_link_libraries(payload-studio PRIVATE payload_studio_app payload_warnings)
endif()
