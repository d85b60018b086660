# payload-cli (headless) and payload-studio (GUI). Thin: wiring only.
add_executable(payload-cli cli_main.cpp cli/CliProject.cpp cli/Commands.cpp cli/SolveCommands.cpp cli/ModelCommand.cpp cli/LimitCommand.cpp cli/SweepCommand.cpp cli/MapCommand.cpp cli/MergeCommand.cpp cli/Shard.cpp cli/LimitViolationsJson.cpp cli/FlagTable.cpp cli/VerbRunner.cpp)
find_package(nlohmann_json 3.10 REQUIRED)
# The verbs' flag tables parse by CLI11 (header-only; included by app/cli/FlagTable.cpp alone).
find_package(CLI11 CONFIG REQUIRED)
target_link_libraries(payload-cli PRIVATE payload_core nlohmann_json::nlohmann_json CLI11::CLI11 payload_warnings)

if(PAYLOAD_BUILD_GUI)
  # The window as a library so the QtTests drive the same code the executable runs.
  add_library(payload_studio_app STATIC
    MainWindow.cpp MainWindowFiles.cpp MainWindowRuns.cpp MainWindowSweep.cpp MainWindowMap.cpp ProjectSession.cpp Autosave.cpp AtomicExport.cpp
    ${PROJECT_SOURCE_DIR}/resources/resources.qrc)
  set_target_properties(payload_studio_app PROPERTIES AUTOMOC ON AUTORCC ON)
  target_link_libraries(payload_studio_app PUBLIC payload_widgets PRIVATE nlohmann_json::nlohmann_json payload_warnings)

  add_executable(payload-studio studio_main.cpp)
  target_link_libraries(payload-studio PRIVATE payload_studio_app payload_warnings)

  include(GNUInstallDirs)
  install(TARGETS payload-studio RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(FILES ${PROJECT_SOURCE_DIR}/resources/payload-studio.desktop
          DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
  install(FILES ${PROJECT_SOURCE_DIR}/resources/payload-studio.svg
          DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
endif()

# Binaries and the arm models (both executables).
include(GNUInstallDirs)
install(TARGETS payload-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/models/ DESTINATION ${CMAKE_INSTALL_DATADIR}/payload-studio/models)
