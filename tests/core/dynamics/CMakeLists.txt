# Dynamics tests (issue 3).
payload_add_gtest(core_dynamics_tests core
  test_armature.cpp
  test_closed_form.cpp
  test_costate_hessian.cpp
  test_derivatives.cpp
  test_energy.cpp
  test_factorisation_reuse.cpp
  test_rnea_adjoint.cpp
)

# orocos-kdl as an independent peer (test-only dependency, never linked into payload_core).
find_package(orocos_kdl REQUIRED)
payload_add_gtest(core_dynamics_kdl_tests core
  test_kdl_peer.cpp
)
target_include_directories(core_dynamics_kdl_tests SYSTEM PRIVATE ${orocos_kdl_INCLUDE_DIRS})
target_link_libraries(core_dynamics_kdl_tests PRIVATE ${orocos_kdl_LIBRARIES})

# Counts heap allocations in the hot path (replaces the global allocation functions, which
# the sanitizers' runtimes replace too: not built in sanitizer builds).
if(NOT PAYLOAD_SANITIZE)
  payload_add_gtest(core_dynamics_alloc_tests core
    test_no_allocation.cpp
  )
endif()
