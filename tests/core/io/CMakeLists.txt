payload_add_gtest(core_io_tests core
  test_project.cpp
  test_shipped_models.cpp
)
# The fuzz findings turned into tests, and bad project fields.
payload_add_gtest(core_input_tests core
  test_fuzz_regressions.cpp
  test_bad_fields.cpp
)
# Assimp's OBJ importer as the independent expectation of our OBJ reader (test_fuzz_regressions).
find_package(assimp REQUIRED)
target_link_libraries(core_input_tests PRIVATE assimp::assimp)
