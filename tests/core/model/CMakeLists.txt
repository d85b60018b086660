payload_add_gtest(core_model_tests core
  test_planar_two_link.cpp
  test_planar_ik.cpp
)
payload_add_gtest(core_urdf_tests core
  test_urdf_loader.cpp
  test_urdf_models.cpp
  test_bad_urdf.cpp
  test_urdf_trees.cpp
  test_motor_data.cpp
  test_mesh.cpp
  test_fuzz_regressions.cpp
)
# Assimp's OBJ importer as the independent expectation of our OBJ reader (test_fuzz_regressions).
find_package(assimp REQUIRED)
target_link_libraries(core_urdf_tests PRIVATE assimp::assimp)
