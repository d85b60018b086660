# payload_widgets: Qt 6 Widgets + Qwt views of core's value types, and the solver worker.
find_package(Qt6 6.2 REQUIRED COMPONENTS Widgets Svg OpenGL OpenGLWidgets)
find_package(Qwt 6.2 REQUIRED)

add_library(payload_widgets STATIC
  ArmGeometry.cpp
  ArmView.cpp
  ArmView3D.cpp
  CostatePlot.cpp
  EndpointEntry.cpp
  JointAnglePlot.cpp
  MotorDialog.cpp
  ParameterPanel.cpp
  ReplayRunner.cpp
  PathPlot.cpp
  PayloadMapPanel.cpp
  PayloadMapPlot.cpp
  PayloadMapRunner.cpp
  SolverController.cpp
  SolverWorker.cpp
  SweepPanel.cpp
  SweepPlot.cpp
  SweepRunner.cpp
  SwitchingPlot.cpp
  TimePlot.cpp
  TipLinkDialog.cpp
  TorquePlot.cpp
  TrajectorySeries.cpp
  ValueControls.cpp
  VelocityPlot.cpp
)
set_target_properties(payload_widgets PROPERTIES AUTOMOC ON)
target_link_libraries(payload_widgets
  PUBLIC payload_core Qt6::Widgets Qt6::Svg Qt6::OpenGL Qt6::OpenGLWidgets Qwt::Qwt
  PRIVATE payload_warnings)
