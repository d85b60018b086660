payload_add_gtest(core_sim_tests core
  test_replay.cpp
)
