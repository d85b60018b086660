payload_add_gtest(core_direct_tests core
  test_certified_search.cpp
  test_direct_limit.cpp
  test_direct_seed.cpp
  test_limit_trajectory.cpp
  test_mesh_refinement.cpp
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
