# The vision service's suites: real gRPC on loopback, the simulator's cameras behind it, the
# image codec, and `pbs vision` / `pbs sim` end to end. Only built with pbs::vision (gRPC).
file(GLOB vision_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(pbs_vision_tests ${vision_test_sources})
target_link_libraries(pbs_vision_tests PRIVATE pbs::vision pbs::sim pbs::core pbs::plugins
  GTest::gtest GTest::gmock GTest::gtest_main)
target_include_directories(pbs_vision_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests)
target_compile_definitions(pbs_vision_tests PRIVATE
  PBS_TEST_DATA_DIR="${CMAKE_SOURCE_DIR}/tests/data"
  PBS_TEST_PLUGIN_DIR="${CMAKE_BINARY_DIR}/tests/plugins"
  PBS_BUILD_BIN_DIR="${CMAKE_BINARY_DIR}/bin"
  PBS_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(pbs_vision_tests pbs_all_plugins pbs)
gtest_discover_tests(pbs_vision_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300
  ENVIRONMENT "TEST_TMPDIR=${PBS_TEST_TMPDIR}" FIXTURES_REQUIRED pbs_test_tmpdir)
