# The simulator's suites: their own executable, because they link Simbody (through pbs::sim).
file(GLOB sim_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(pbs_sim_tests ${sim_test_sources})
target_link_libraries(pbs_sim_tests PRIVATE pbs::sim pbs::core pbs::plugins pbs::maps pbs::trees
  GTest::gtest GTest::gmock GTest::gtest_main)
target_include_directories(pbs_sim_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests)
gtest_discover_tests(pbs_sim_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300
  ENVIRONMENT "TEST_TMPDIR=${PBS_TEST_TMPDIR}" FIXTURES_REQUIRED pbs_test_tmpdir)
target_compile_definitions(pbs_sim_tests PRIVATE
  PBS_TEST_DATA_DIR="${CMAKE_SOURCE_DIR}/tests/data"
  PBS_TEST_PLUGIN_DIR="${CMAKE_BINARY_DIR}/tests/plugins"
  PBS_BUILD_PLUGIN_DIR="${PBS_PLUGIN_BUILD_DIR}"
  PBS_BUILD_BIN_DIR="${CMAKE_BINARY_DIR}/bin"
  PBS_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(pbs_sim_tests pbs_all_plugins pbs_test_plugins pbs)
