# Plugins built only for tests: a good one, libraries the host must refuse at load, and plugins
# that fail while the strategy runs. Each group goes to its own folder with its manifests so a
# test can scan exactly that folder.
add_custom_target(pbs_test_plugins)
set(out ${CMAKE_CURRENT_BINARY_DIR})

pbs_add_plugin(pbs_test_good_map SOURCES good_map.cpp MANIFEST good/good_map.json
  NO_INSTALL OUTPUT_DIRECTORY ${out}/good)
pbs_add_plugin(pbs_test_range_map SOURCES good_map.cpp MANIFEST out_of_range/range_map.json
  NO_INSTALL OUTPUT_DIRECTORY ${out}/out_of_range)
pbs_add_plugin(pbs_test_no_entry SOURCES no_entry.cpp MANIFEST no_entry/no_entry.json
  NO_INSTALL OUTPUT_DIRECTORY ${out}/no_entry)
pbs_add_plugin(pbs_test_wrong_kind SOURCES good_map.cpp MANIFEST wrong_kind/wrong_kind.json
  NO_INSTALL OUTPUT_DIRECTORY ${out}/wrong_kind)
set(test_plugins pbs_test_good_map pbs_test_range_map pbs_test_no_entry pbs_test_wrong_kind)

# broken/: one library per way of breaking the contract at load (broken_entry.cpp), each with a
# manifest named after it: the host must refuse all of them and load nothing else wrongly.
set(breaks abi_major abi_minor_newer old_abi compiler library_abi null_create null_destroy
  null_name empty_name bad_kind create_null create_throws create_throws_int params_throw
  nan_default min_above_max default_outside duplicate_name integer_fraction entry_throws)
foreach(b IN LISTS breaks)
  string(REPLACE "_" ";" words ${b})
  set(enumerator "kBreak")
  foreach(w IN LISTS words)
    string(SUBSTRING ${w} 0 1 first)
    string(TOUPPER ${first} first)
    string(SUBSTRING ${w} 1 -1 rest)
    string(APPEND enumerator ${first}${rest})
  endforeach()
  set(manifest ${CMAKE_CURRENT_BINARY_DIR}/manifests/${b}.json)
  file(CONFIGURE OUTPUT ${manifest} CONTENT
"{\"name\": \"${b}\", \"kind\": \"base_map\", \"version\": \"0.1.0\",
 \"library\": \"libpbs_test_broken_${b}.so\"}
")
  pbs_add_plugin(pbs_test_broken_${b} SOURCES broken_entry.cpp MANIFEST ${manifest}
    NO_INSTALL OUTPUT_DIRECTORY ${out}/broken)
  target_compile_definitions(pbs_test_broken_${b} PRIVATE PBS_TEST_BREAK=${enumerator})
  list(APPEND test_plugins pbs_test_broken_${b})
endforeach()

# faulty/: plugins that load fine and fail in the tick as their `mode` parameter says.
foreach(kind formula condition map skill)
  pbs_add_plugin(pbs_test_faulty_${kind} SOURCES faulty/faulty_${kind}.cpp
    MANIFEST faulty/faulty_${kind}.json NO_INSTALL OUTPUT_DIRECTORY ${out}/faulty)
  list(APPEND test_plugins pbs_test_faulty_${kind})
endforeach()

# The tutorial skill of examples/ (built against the installed SDK by `out_of_tree_skill`), built
# here too so the GUI, simulator and station suites load it as a real library.
pbs_add_plugin(wave SOURCES ${CMAKE_SOURCE_DIR}/examples/skill_tutorial/wave.cpp
  MANIFEST ${CMAKE_SOURCE_DIR}/examples/skill_tutorial/wave.json NO_INSTALL OUTPUT_DIRECTORY ${out}/wave)
pbs_add_plugin(pbs_test_wave_again SOURCES ${CMAKE_SOURCE_DIR}/examples/skill_tutorial/wave.cpp
  MANIFEST dup_skill/wave_again.json NO_INSTALL OUTPUT_DIRECTORY ${out}/dup_skill)
list(APPEND test_plugins wave pbs_test_wave_again)

foreach(t IN LISTS test_plugins)
  add_dependencies(pbs_test_plugins ${t})
endforeach()
