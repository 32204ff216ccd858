# The fuzz targets as CTest smoke runs: when clang and its libFuzzer runtime are here, they are
# built in their own tree (build/fuzz: clang, ASan + UBSan, as part of the normal build) and each
# runs a few seconds on its corpus in tests/fuzz/corpus/. A minute each: scripts/fuzz.sh.
option(PBS_FUZZ_SMOKE "Build the libFuzzer targets with clang and run each briefly from CTest" ON)
set(PBS_FUZZ_SMOKE_SECONDS 3 CACHE STRING "Seconds each fuzz target runs under CTest")
if(NOT PBS_FUZZ_SMOKE)
  return()
endif()
find_program(PBS_CLANGXX NAMES clang++ clang++-14)
set(pbs_fuzz_runtime "")
if(PBS_CLANGXX)
  execute_process(COMMAND ${PBS_CLANGXX} -print-runtime-dir OUTPUT_VARIABLE pbs_rt_dir
    OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  file(GLOB pbs_fuzz_runtime "${pbs_rt_dir}/libclang_rt.fuzzer-*.a")
endif()
if(NOT PBS_CLANGXX OR NOT pbs_fuzz_runtime)
  message(STATUS "Fuzz smoke tests: off (needs clang and libclang-rt-14-dev; scripts/setup.sh "
    "installs them)")
  return()
endif()
message(STATUS "Fuzz smoke tests: on (${PBS_CLANGXX}, ${PBS_FUZZ_SMOKE_SECONDS} s each)")

include(ExternalProject)
include(${CMAKE_CURRENT_LIST_DIR}/targets.cmake)
set(pbs_fuzz_dir ${CMAKE_BINARY_DIR}/fuzz)
set(pbs_fuzz_cmake_args -DCMAKE_CXX_COMPILER=${PBS_CLANGXX} -DCMAKE_BUILD_TYPE=RelWithDebInfo
  -DPBS_BUILD_FUZZERS=ON -DPBS_BUILD_TESTS=OFF -DPBS_BUILD_BENCH=OFF)
if(CMAKE_GENERATOR MATCHES "Makefiles")
  set(pbs_fuzz_build_command $(MAKE) pbs_fuzzers)  # shares the parent's -j
else()
  set(pbs_fuzz_build_command ${CMAKE_COMMAND} --build <BINARY_DIR> --target pbs_fuzzers)
endif()
ExternalProject_Add(pbs_fuzz_build
  SOURCE_DIR ${CMAKE_SOURCE_DIR}
  BINARY_DIR ${pbs_fuzz_dir}
  CMAKE_ARGS ${pbs_fuzz_cmake_args}
  BUILD_COMMAND ${pbs_fuzz_build_command}
  BUILD_ALWAYS ON
  INSTALL_COMMAND "")

foreach(name IN LISTS pbs_fuzz_names)
  add_test(NAME fuzz_${name}
    COMMAND bash ${CMAKE_SOURCE_DIR}/scripts/fuzz.sh --bin ${pbs_fuzz_dir}/bin
      --work ${CMAKE_BINARY_DIR}/fuzz-runs --time ${PBS_FUZZ_SMOKE_SECONDS} ${name})
  set_tests_properties(fuzz_${name} PROPERTIES TIMEOUT 120 LABELS fuzz)
endforeach()
