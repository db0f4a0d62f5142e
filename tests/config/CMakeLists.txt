# Unit tests of sinterbed_config: the field tables read, default, check and document a table.
add_executable(sinterbed_config_tests test_field_table.cpp)
target_link_libraries(sinterbed_config_tests PRIVATE sinterbed_config GTest::gtest_main)
target_compile_options(sinterbed_config_tests PRIVATE -Wall -Wextra)
gtest_discover_tests(sinterbed_config_tests TEST_PREFIX "config." DISCOVERY_TIMEOUT 30)
