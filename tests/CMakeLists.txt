# GoogleTest suites. tests/<part>/ mirrors the source tree; every test_*.cpp under core/, plugins/,
# maps/ and trees/ goes into one executable (one link, fast to build) that links the built-in
# plugins statically. Suites that need Qt or Simbody live in their own executables.
find_package(GTest REQUIRED)
include(GoogleTest)

# Every test's scratch files (gtest's TempDir(), which FreshPath and FreshDir use) go under this
# build's folder, not under a /tmp shared by every checkout: two test runs at once, in two clones,
# would otherwise overwrite each other's files of the same test's name.
# A fixture makes the folder again before the tests that use it, should it have been deleted.
set(PBS_TEST_TMPDIR "${CMAKE_BINARY_DIR}/test-tmp")
file(MAKE_DIRECTORY "${PBS_TEST_TMPDIR}")
add_test(NAME test_tmpdir COMMAND ${CMAKE_COMMAND} -E make_directory "${PBS_TEST_TMPDIR}")
set_tests_properties(test_tmpdir PROPERTIES FIXTURES_SETUP pbs_test_tmpdir)

add_subdirectory(plugins)
if(TARGET pbs_sim)
  add_subdirectory(sim)
endif()
if(TARGET pbs_tune)
  add_subdirectory(tune)
endif()
if(TARGET pbs_gui)
  add_subdirectory(gui)
endif()
if(TARGET pbs_vision)
  add_subdirectory(vision)
endif()

file(GLOB_RECURSE unit_sources CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/core/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/plugins/test_*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/maps/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/trees/*.cpp)
add_executable(pbs_unit_tests ${unit_sources})
target_link_libraries(pbs_unit_tests PRIVATE pbs::core pbs::plugins pbs::maps pbs::trees
  GTest::gtest GTest::gmock GTest::gtest_main ZLIB::ZLIB)
target_include_directories(pbs_unit_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_SOURCE_DIR})
target_compile_definitions(pbs_unit_tests PRIVATE
  PBS_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  PBS_TEST_PLUGIN_DIR="${CMAKE_CURRENT_BINARY_DIR}/plugins"
  PBS_BUILD_PLUGIN_DIR="${PBS_PLUGIN_BUILD_DIR}"
  PBS_BUILD_BIN_DIR="${CMAKE_BINARY_DIR}/bin"
  PBS_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(pbs_unit_tests pbs_all_plugins pbs_test_plugins pbs)
if(TARGET pbs-gui)
  # The command-line tests check the window's flags and messages too.
  add_dependencies(pbs_unit_tests pbs-gui)
  target_compile_definitions(pbs_unit_tests PRIVATE PBS_TEST_HAS_GUI=1)
endif()
gtest_discover_tests(pbs_unit_tests DISCOVERY_TIMEOUT 60
  PROPERTIES TIMEOUT 120 ENVIRONMENT "TEST_TMPDIR=${PBS_TEST_TMPDIR}"
    FIXTURES_REQUIRED pbs_test_tmpdir)

# The SDK as a plugin author gets it: install PBS into a scratch prefix, build the tutorial base
# map in examples/ as a separate CMake project against it, and have the installed pbs list it.
add_test(NAME out_of_tree_plugin
  COMMAND ${CMAKE_COMMAND} -E env bash ${CMAKE_SOURCE_DIR}/scripts/test_out_of_tree_plugin.sh
    ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR}/examples/base_map_tutorial ${CMAKE_BINARY_DIR}/out_of_tree)
set_tests_properties(out_of_tree_plugin PROPERTIES TIMEOUT 600)
# The same for a skill: the tutorial's Wave, listed, handed out by `pbs eval`, played by
# `pbs match` (docs/plugins.md, Skills). It installs into its own prefix.
add_test(NAME out_of_tree_skill
  COMMAND ${CMAKE_COMMAND} -E env bash ${CMAKE_SOURCE_DIR}/scripts/test_out_of_tree_skill.sh
    ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR}/examples/skill_tutorial ${CMAKE_BINARY_DIR}/out_of_tree_skill)
set_tests_properties(out_of_tree_skill PROPERTIES TIMEOUT 600)
# The same for a formula and a tree condition (race_pass, ball_in_our_half): listed, scoring the
# passes of `pbs eval` as the formula's arithmetic says, taking the condition's branches, played.
add_test(NAME out_of_tree_formula_condition
  COMMAND ${CMAKE_COMMAND} -E env bash ${CMAKE_SOURCE_DIR}/scripts/test_out_of_tree_formula_condition.sh
    ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR}/examples/formula_tutorial
    ${CMAKE_SOURCE_DIR}/examples/condition_tutorial ${CMAKE_BINARY_DIR}/out_of_tree_formula_condition)
set_tests_properties(out_of_tree_formula_condition PROPERTIES TIMEOUT 600)
# All three install and compile: run alone, so the suites that time real loops (the station at 25 Hz,
# the window's alerts) do not share the machine's two cores with a compiler.
set_tests_properties(out_of_tree_plugin out_of_tree_skill out_of_tree_formula_condition
  PROPERTIES RUN_SERIAL TRUE)

# The command line, end to end.
add_test(NAME cli_unknown_command COMMAND pbs frobnicate)
set_tests_properties(cli_unknown_command PROPERTIES WILL_FAIL TRUE)

# The seed team's programs against ours, over loopback UDP: peers in Python that behave like
# their Go robot, their Webots controller and their base station (tests/core/seed_peers/).
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  set(seed_peers ${CMAKE_CURRENT_SOURCE_DIR}/core/seed_peers)
  add_test(NAME seed_robots_drive_pbs_station
    COMMAND ${Python3_EXECUTABLE} ${seed_peers}/test_station_with_seed_robots.py
      $<TARGET_FILE:pbs> ${CMAKE_SOURCE_DIR}/config/network/lar-sim.json)
  add_test(NAME seed_base_station_reads_pbs_sim
    COMMAND ${Python3_EXECUTABLE} ${seed_peers}/test_sim_with_seed_base_station.py
      $<TARGET_FILE:pbs> ${CMAKE_SOURCE_DIR}/config/network/lar-sim.json)
  set_tests_properties(seed_robots_drive_pbs_station seed_base_station_reads_pbs_sim
    PROPERTIES TIMEOUT 120)
else()
  message(STATUS "python3 not found: the seed-peer tests (tests/core/seed_peers) are off")
endif()

# The libFuzzer targets, built with clang in their own tree and run a few seconds each.
include(${CMAKE_CURRENT_SOURCE_DIR}/fuzz/smoke.cmake)
