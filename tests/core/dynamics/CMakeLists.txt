# Dynamics tests (issue 3).
payload_add_gtest(core_dynamics_tests core
  test_closed_form.cpp
  test_derivatives.cpp
  test_energy.cpp
)
