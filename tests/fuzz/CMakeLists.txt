# libFuzzer targets, one per decoder: fuzz_<codec>_<message>. Built only with
# -DPBS_BUILD_FUZZERS=ON and clang; see docs/fuzzing.md.
set(pbs_fuzz_decoders
  native:report native:command native:pid
  lar_text:report lar_text:command lar_text:pid)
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
endforeach()
