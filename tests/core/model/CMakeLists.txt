payload_add_gtest(core_model_tests core
  test_planar_two_link.cpp
)
