payload_add_gtest(core_bvp_tests core
  test_collocation.cpp
  test_staircase_lu.cpp
  test_parallel_points.cpp
)
