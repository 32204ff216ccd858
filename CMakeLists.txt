cmake_minimum_required(VERSION 3.25)
project(pbs VERSION 0.1.0 DESCRIPTION "Probability-Based Strategy base station" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(PBS_BUILD_TESTS "Build the GoogleTest suites" ON)
option(PBS_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(PBS_BUILD_FUZZERS "Build the libFuzzer targets (decoders, loaders, RefBox, log; clang only)" OFF)
option(PBS_WERROR "Treat compiler warnings as errors (scripts/setup.sh, and so CI, turn it on)" OFF)

find_program(PBS_CCACHE ccache)
if(PBS_CCACHE)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${PBS_CCACHE})
endif()

include(GNUInstallDirs)
# One layout for the build tree and the install tree, so `pbs` finds its plugins and data the
# same way in both: bin/, lib/pbs/plugins/, share/pbs/.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(PBS_PLUGIN_BUILD_DIR ${CMAKE_BINARY_DIR}/lib/pbs/plugins)
set(PBS_PLUGIN_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/pbs/plugins)
set(PBS_SHARE_BUILD_DIR ${CMAKE_BINARY_DIR}/share/pbs)
set(PBS_SHARE_INSTALL_DIR ${CMAKE_INSTALL_DATADIR}/pbs)
# The installed pbs looks in <bin>/../lib/pbs/plugins; keep lib (not lib64 / multiarch) for that.
if(NOT CMAKE_INSTALL_LIBDIR STREQUAL "lib")
  set(PBS_PLUGIN_INSTALL_DIR lib/pbs/plugins)
endif()
file(MAKE_DIRECTORY ${PBS_PLUGIN_BUILD_DIR} ${PBS_SHARE_BUILD_DIR})

# The project's warnings are a target: everything built here links pbs::sdk, which carries them
# in the build tree only, so a plugin built against the installed SDK keeps its own flags.
add_library(pbs_warnings INTERFACE)
add_library(pbs::warnings ALIAS pbs_warnings)
target_compile_options(pbs_warnings INTERFACE -Wall -Wextra -Wpedantic
  $<$<BOOL:${PBS_WERROR}>:-Werror>)
if(PBS_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "PBS_BUILD_FUZZERS needs clang: -DCMAKE_CXX_COMPILER=clang++ (see docs/fuzzing.md)")
  endif()
  # Coverage feedback and sanitizers in everything the fuzz targets link (pbs_core).
  # Undefined behaviour stops the run (-fno-sanitize-recover) so that libFuzzer reports it.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
    -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined -fno-sanitize-recover=all)
  # The usual libFuzzer convention: the native codec then ignores its CRC, or no mutation would
  # ever get past it.
  add_compile_definitions(FUZZING_BUILD_MODE_UNSAFE_FOR_PRODUCTION)
endif()

find_package(nlohmann_json 3.2 REQUIRED)
find_package(Boost 1.74 REQUIRED)
find_package(Threads REQUIRED)
# zlib: CRC-32 (robot link, logs, PNG), Adler-32 and deflate (compressed PNG heat maps).
find_package(ZLIB REQUIRED)

include(cmake/PbsPlugin.cmake)
include(cmake/PbsBuiltinPlugins.cmake)

# Data folders (config/, trees/) are linked into the build's share/pbs so that editing them in
# the source tree takes effect with no rebuild; `cmake --install` copies them.
foreach(data_dir config trees)
  if(NOT EXISTS ${PBS_SHARE_BUILD_DIR}/${data_dir})
    file(CREATE_LINK ${CMAKE_SOURCE_DIR}/${data_dir} ${PBS_SHARE_BUILD_DIR}/${data_dir} SYMBOLIC)
  endif()
  # Only the data: trees/ also holds the CMakeLists.txt that builds its conditions.
  install(DIRECTORY ${data_dir}/ DESTINATION ${PBS_SHARE_INSTALL_DIR}/${data_dir}
    PATTERN "CMakeLists.txt" EXCLUDE)
endforeach()

add_subdirectory(plugins/sdk)
add_subdirectory(core)
add_subdirectory(vision)
add_subdirectory(plugins)
add_subdirectory(maps)
add_subdirectory(trees)
add_subdirectory(sim)
add_subdirectory(tune)
add_subdirectory(gui)
add_subdirectory(apps)

if(PBS_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(PBS_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(PBS_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()

# The installable SDK: headers, pbs::sdk, pbs_add_plugin().
include(CMakePackageConfigHelpers)
install(EXPORT pbsTargets NAMESPACE pbs:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/pbs)
configure_package_config_file(cmake/pbsConfig.cmake.in ${CMAKE_BINARY_DIR}/pbsConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/pbs)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/pbsConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_BINARY_DIR}/pbsConfig.cmake ${CMAKE_BINARY_DIR}/pbsConfigVersion.cmake
  cmake/PbsPlugin.cmake DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/pbs)
