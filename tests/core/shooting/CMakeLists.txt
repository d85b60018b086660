payload_add_gtest(core_shooting_tests core
  test_shooting.cpp
)
