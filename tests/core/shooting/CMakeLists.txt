payload_add_gtest(core_shooting_tests core
  test_shooting.cpp
  test_paper_crosscheck.cpp
)
