payload_add_gtest(core_direct_tests core
  test_certified_search.cpp
  test_direct_limit.cpp
  test_direct_seed.cpp
  test_limit_trajectory.cpp
  test_mesh_refinement.cpp
  test_open_loop_amplification.cpp
  test_path_limit_cache.cpp
)
# The transcription's private header includes IPOPT's.
target_link_libraries(core_direct_tests PRIVATE PkgConfig::IPOPT)

# The limit's exported trajectory replayed through orocos-kdl (test-only peer, as in
# tests/core/dynamics: not with PAYLOAD_ARCH).
if(NOT PAYLOAD_ARCH)
  find_package(orocos_kdl REQUIRED)
  payload_add_gtest(core_direct_kdl_tests core
    test_limit_replay_kdl.cpp
  )
  target_include_directories(core_direct_kdl_tests SYSTEM PRIVATE ${orocos_kdl_INCLUDE_DIRS})
  target_link_libraries(core_direct_kdl_tests PRIVATE ${orocos_kdl_LIBRARIES})
endif()

# The certified search on the PUMA 560, a six-joint arm with a gripper and random three-link
# tasks (about three minutes of one core): label
# `slow`, in the default build only; the sanitizer builds run the same code paths on the
# two-link cases of core_direct_tests.
if(NOT PAYLOAD_SANITIZE)
  payload_add_gtest(core_direct_slow_tests slow
    test_certified_search_slow.cpp
  )
endif()
