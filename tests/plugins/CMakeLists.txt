# Plugins built only for tests: a good one, and libraries that must be refused (no entry point,
# another ABI major, a kind that contradicts the manifest). Each goes to its own folder with its
# manifest so a test can scan exactly that folder.
add_custom_target(pbs_test_plugins)
set(out ${CMAKE_CURRENT_BINARY_DIR})

pbs_add_plugin(pbs_test_good_map SOURCES good_map.cpp MANIFEST good/good_map.json
  NO_INSTALL OUTPUT_DIRECTORY ${out}/good)
pbs_add_plugin(pbs_test_range_map SOURCES good_map.cpp MANIFEST out_of_range/range_map.json
  NO_INSTALL OUTPUT_DIRECTORY ${out}/out_of_range)
pbs_add_plugin(pbs_test_no_entry SOURCES no_entry.cpp MANIFEST no_entry/no_entry.json
  NO_INSTALL OUTPUT_DIRECTORY ${out}/no_entry)
pbs_add_plugin(pbs_test_abi SOURCES good_map.cpp MANIFEST abi_mismatch/abi_map.json
  NO_INSTALL OUTPUT_DIRECTORY ${out}/abi_mismatch)
target_compile_definitions(pbs_test_abi PRIVATE PBS_SDK_ABI_MAJOR=99 PBS_SDK_ABI_MINOR=3)
pbs_add_plugin(pbs_test_wrong_kind SOURCES good_map.cpp MANIFEST wrong_kind/wrong_kind.json
  NO_INSTALL OUTPUT_DIRECTORY ${out}/wrong_kind)
# The tutorial skill of examples/ (built against the installed SDK by `out_of_tree_skill`), built
# here too so the GUI, simulator and station suites load it as a real library.
pbs_add_plugin(wave SOURCES ${CMAKE_SOURCE_DIR}/examples/skill_tutorial/wave.cpp
  MANIFEST ${CMAKE_SOURCE_DIR}/examples/skill_tutorial/wave.json NO_INSTALL OUTPUT_DIRECTORY ${out}/wave)
pbs_add_plugin(pbs_test_wave_again SOURCES ${CMAKE_SOURCE_DIR}/examples/skill_tutorial/wave.cpp
  MANIFEST dup_skill/wave_again.json NO_INSTALL OUTPUT_DIRECTORY ${out}/dup_skill)
foreach(t pbs_test_good_map pbs_test_range_map pbs_test_no_entry pbs_test_abi pbs_test_wrong_kind
    wave pbs_test_wave_again)
  add_dependencies(pbs_test_plugins ${t})
endforeach()
