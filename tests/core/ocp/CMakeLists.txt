payload_add_gtest(core_ocp_tests core
  test_formulation.cpp
  test_hamiltonian_system.cpp
  test_joint_limits.cpp
  test_light_joints.cpp
  test_max_payload_search.cpp
)
# The workspace map and the spatial inverse kinematics it uses (a target of their own: small to build).
payload_add_gtest(core_map_tests core
  test_payload_map.cpp
  test_spatial_ik.cpp
)
