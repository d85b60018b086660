# Project files (core/io): loading, bad fields, the fuzz findings of the project loader, and
# every shipped models/*/*.json through the loader payload-cli uses.
payload_add_gtest(core_io_tests core
  test_project.cpp
  test_shipped_models.cpp
  test_bad_fields.cpp
  test_fuzz_regressions.cpp
)
