# The input caps of core/base/InputLimits.hpp, as the URDF, mesh and project loaders enforce them.
payload_add_gtest(core_base_tests core
  test_input_limits.cpp
)
