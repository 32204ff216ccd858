# `pbs tune`'s suites: their own executable (pagmo2 and, through pbs::sim, Simbody).
file(GLOB tune_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(pbs_tune_tests ${tune_test_sources})
target_link_libraries(pbs_tune_tests PRIVATE pbs::tune pbs::sim pbs::core pbs::plugins pbs::maps
  pbs::trees GTest::gtest GTest::gmock GTest::gtest_main)
target_include_directories(pbs_tune_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests)
target_compile_definitions(pbs_tune_tests PRIVATE
  PBS_TEST_DATA_DIR="${CMAKE_SOURCE_DIR}/tests/data"
  PBS_TEST_PLUGIN_DIR="${CMAKE_BINARY_DIR}/tests/plugins"
  PBS_BUILD_BIN_DIR="${CMAKE_BINARY_DIR}/bin"
  PBS_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(pbs_tune_tests pbs_all_plugins pbs)
gtest_discover_tests(pbs_tune_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600
  ENVIRONMENT "TEST_TMPDIR=${PBS_TEST_TMPDIR}" FIXTURES_REQUIRED pbs_test_tmpdir)

# A real mpirun on localhost (3 ranks on 2 cores: --oversubscribe; as root: --allow-run-as-root).
if(PBS_TUNE_MPI AND PBS_MPIEXEC)
  add_test(NAME tune_mpirun_matches_jobs_and_survives_a_killed_worker
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mpi_tune.sh $<TARGET_FILE:pbs> ${PBS_MPIEXEC}
      ${CMAKE_CURRENT_BINARY_DIR}/mpi_tune)
  # Three processes on two cores: it takes both from ctest -j2.
  set_tests_properties(tune_mpirun_matches_jobs_and_survives_a_killed_worker PROPERTIES
    TIMEOUT 900 PROCESSORS 2)
endif()
