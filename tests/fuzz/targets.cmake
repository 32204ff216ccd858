# The libFuzzer targets: robot-link decoders (codec:message) and the loaders. Read by
# tests/fuzz/CMakeLists.txt (which builds them) and tests/fuzz/smoke.cmake (which runs them).
set(pbs_fuzz_decoders
  native:report native:command native:pid
  lar_text:report lar_text:command lar_text:pid)
set(pbs_fuzz_loaders json situation strategy_config game_tree player_tree formations
  network_config manifest weights log_header decision log_reader refbox_framer refbox_parser
  refbox_script)
set(pbs_fuzz_names "")
foreach(pair IN LISTS pbs_fuzz_decoders)
  string(REPLACE ":" "_" n ${pair})
  list(APPEND pbs_fuzz_names ${n})
endforeach()
list(APPEND pbs_fuzz_names ${pbs_fuzz_loaders})
