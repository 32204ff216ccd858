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
foreach(t pbs_test_good_map pbs_test_range_map pbs_test_no_entry pbs_test_abi pbs_test_wrong_kind)
  add_dependencies(pbs_test_plugins ${t})
endforeach()
