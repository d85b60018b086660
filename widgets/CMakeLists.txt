# payload_widgets: Qt 6 Widgets + Qwt views of core's value types, and the solver worker.
find_package(Qt6 6.2 REQUIRED COMPONENTS Widgets Svg)
find_package(Qwt 6.2 REQUIRED)

add_library(payload_widgets STATIC
  ArmGeometry.cpp
  ArmView.cpp
  CostatePlot.cpp
  MotorDialog.cpp
  ParameterPanel.cpp
  PathPlot.cpp
  SolverController.cpp
  SolverWorker.cpp
  SweepPanel.cpp
  SweepPlot.cpp
  SweepRunner.cpp
  SwitchingPlot.cpp
  TimePlot.cpp
  TorquePlot.cpp
  TrajectorySeries.cpp
  ValueControls.cpp
  VelocityPlot.cpp
)
set_target_properties(payload_widgets PROPERTIES AUTOMOC ON)
target_link_libraries(payload_widgets
  PUBLIC payload_core Qt6::Widgets Qt6::Svg Qwt::Qwt
  PRIVATE payload_warnings)
