# CLI end to end.
add_test(NAME cli.version COMMAND payload-cli --version)
set_tests_properties(cli.version PROPERTIES LABELS app PASS_REGULAR_EXPRESSION "^payload-cli ${PROJECT_VERSION}")
add_test(NAME cli.help COMMAND payload-cli --help)
set_tests_properties(cli.help PROPERTIES LABELS app PASS_REGULAR_EXPRESSION "Usage: payload-cli")
add_test(NAME cli.unknown_command COMMAND payload-cli frobnicate)
set_tests_properties(cli.unknown_command PROPERTIES LABELS app WILL_FAIL TRUE)
