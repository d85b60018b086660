payload_add_gtest(core_ocp_tests core
  test_hamiltonian_system.cpp
)
