payload_add_gtest(core_io_tests core
  test_project.cpp
)
# Size, joint, link and vertex caps (issue 8) and the fuzz findings turned into tests.
payload_add_gtest(core_input_tests core
  test_input_limits.cpp
  test_fuzz_regressions.cpp
  test_bad_fields.cpp
)
