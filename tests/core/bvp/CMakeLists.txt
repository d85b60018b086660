# Boundary-value solvers (core/bvp): collocation and its staircase LU, the parallel point
# evaluation, multiple shooting and its CVODES segment integrator, and shooting against
# collocation on the paper's case through solveOcp.
payload_add_gtest(core_bvp_tests core
  test_collocation.cpp
  test_staircase_lu.cpp
  test_parallel_points.cpp
  test_shooting.cpp
  test_paper_crosscheck.cpp
)
