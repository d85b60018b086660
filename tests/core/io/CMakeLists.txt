payload_add_gtest(core_io_tests core
  test_project.cpp
)
