# Dynamics tests (core/dynamics): RNEA, CRBA, their derivatives, the planar kernel, energy
# conservation, rotor inertia, factorisation reuse.
payload_add_gtest(core_dynamics_tests core
  test_armature.cpp
  test_closed_form.cpp
  test_costate_hessian.cpp
  test_derivatives.cpp
  test_energy.cpp
  test_factorisation_reuse.cpp
  test_planar_kernel.cpp
  test_rnea_adjoint.cpp
)
# The energy test integrates the forward dynamics with CVODES itself.
find_package(SUNDIALS REQUIRED)
target_link_libraries(core_dynamics_tests PRIVATE
  SUNDIALS::cvodes_shared SUNDIALS::nvecserial_shared SUNDIALS::sunmatrixdense_shared SUNDIALS::sunlinsoldense_shared)

# orocos-kdl as an independent peer (test-only dependency, never linked into payload_core).
# Not with PAYLOAD_ARCH: Debian's libkdl is built for the default instruction set, and its
# Eigen objects then have another alignment than ours (AVX: 32 bytes), which crashes.
if(NOT PAYLOAD_ARCH)
  find_package(orocos_kdl REQUIRED)
  payload_add_gtest(core_dynamics_kdl_tests core
    test_kdl_peer.cpp
  )
  target_include_directories(core_dynamics_kdl_tests SYSTEM PRIVATE ${orocos_kdl_INCLUDE_DIRS})
  target_link_libraries(core_dynamics_kdl_tests PRIVATE ${orocos_kdl_LIBRARIES})
else()
  message(STATUS "PAYLOAD_ARCH=${PAYLOAD_ARCH}: the KDL peer test is left out (libkdl's Eigen ABI)")
endif()

# Counts heap allocations in the hot path (replaces the global allocation functions, which
# the sanitizers' runtimes replace too: not built in sanitizer builds).
if(NOT PAYLOAD_SANITIZE)
  payload_add_gtest(core_dynamics_alloc_tests core
    test_no_allocation.cpp
  )
endif()
