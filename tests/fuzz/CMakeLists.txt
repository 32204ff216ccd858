# libFuzzer targets, built only with -DPBS_BUILD_FUZZERS=ON and clang (docs/fuzzing.md):
# fuzz_<codec>_<message> for every robot-link decoder, and one target for every JSON loader, the
# RefBox framer, parser and script, and the log reader. `pbs_fuzzers` builds them all. Their seed
# corpus is tests/fuzz/corpus/<name>/ (written by scripts/make_fuzz_corpus.py).
include(${CMAKE_CURRENT_SOURCE_DIR}/targets.cmake)
add_custom_target(pbs_fuzzers)

foreach(pair IN LISTS pbs_fuzz_decoders)
  string(REPLACE ":" ";" parts ${pair})
  list(GET parts 0 codec)
  list(GET parts 1 message)
  string(REPLACE "_" "-" codec_name ${codec})
  set(target fuzz_${codec}_${message})
  add_executable(${target} fuzz_decoder.cpp)
  target_link_libraries(${target} PRIVATE pbs::core)
  target_compile_definitions(${target} PRIVATE PBS_FUZZ_CODEC="${codec_name}"
    PBS_FUZZ_MESSAGE_${message}=1)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  add_dependencies(pbs_fuzzers ${target})
endforeach()

# The loaders link the built-in plugins statically: trees need their conditions, the config its
# formulae, a weights file the base maps.
foreach(name IN LISTS pbs_fuzz_loaders)
  set(target fuzz_${name})
  add_executable(${target} fuzz_loaders.cpp)
  target_link_libraries(${target} PRIVATE pbs::core pbs::plugins pbs::maps)
  target_compile_definitions(${target} PRIVATE PBS_FUZZ_${name}=1)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  add_dependencies(pbs_fuzzers ${target})
endforeach()
