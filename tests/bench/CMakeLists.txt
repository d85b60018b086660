# Benchmarks: built, never run as pass/fail tests.
find_package(benchmark REQUIRED)

# Dynamics: q̈, its first derivatives and the costate terms per arm (docs/performance.md).
add_executable(bench_dynamics bench_dynamics.cpp)
target_link_libraries(bench_dynamics PRIVATE payload_core benchmark::benchmark payload_warnings)
target_compile_definitions(bench_dynamics PRIVATE PAYLOAD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Solver: cold solve, warm re-solve, maximum-payload search on the paper's case.
add_executable(bench_solver bench_solver.cpp)
target_link_libraries(bench_solver PRIVATE payload_core benchmark::benchmark payload_warnings)
target_compile_definitions(bench_solver PRIVATE PAYLOAD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(bench_solver PRIVATE ${PROJECT_SOURCE_DIR})

# GUI responsiveness while a slider is dragged (docs/gui.md).
if(PAYLOAD_BUILD_GUI)
  add_executable(bench_gui_responsiveness bench_gui_responsiveness.cpp)
  set_target_properties(bench_gui_responsiveness PROPERTIES AUTOMOC ON)
  find_package(Qt6 REQUIRED COMPONENTS Test)
  target_link_libraries(bench_gui_responsiveness PRIVATE payload_studio_app Qt6::Test payload_warnings)
endif()
