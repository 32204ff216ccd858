# pbs::core: the runtime. Neither Qt nor Simbody may appear here. Every .cpp under src/ is part
# of it; the few that include Boost.Asio or Boost.DLL keep those headers to themselves.
file(GLOB_RECURSE core_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(pbs_core STATIC ${core_sources})
add_library(pbs::core ALIAS pbs_core)
target_include_directories(pbs_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(pbs_core PUBLIC pbs::sdk nlohmann_json::nlohmann_json
  PRIVATE Boost::headers ${CMAKE_DL_LIBS} Threads::Threads ZLIB::ZLIB)
# NLopt fits the probability formulae's parameters to logged outcomes (calibration.cpp,
# docs/calibration.md): a derivative-free, bound-constrained local optimiser, nothing else uses it.
find_package(NLopt CONFIG REQUIRED)
target_link_libraries(pbs_core PRIVATE NLopt::nlopt)
target_compile_definitions(pbs_core PUBLIC PBS_VERSION="${PROJECT_VERSION}")
# The heat maps' fused clip / rule / max pass only vectorises with these (no errno from math,
# no NaN or inf in the maps: the engine refuses non-finite plugin values).
set_source_files_properties(src/heat_map.cpp src/heat_map_tiles.cpp src/positioning.cpp
  PROPERTIES COMPILE_OPTIONS
  "-fno-math-errno;-ffinite-math-only;-fno-signed-zeros;-fno-trapping-math")
# The commit a log header names, read when CMake configures (re-run cmake to refresh it), into a
# generated source of its own so a new commit recompiles one file. "unknown" outside a git checkout.
find_package(Git QUIET)
set(PBS_GIT_COMMIT "unknown")
if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse --short=12 HEAD
    WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} OUTPUT_VARIABLE pbs_git_head
    RESULT_VARIABLE pbs_git_result OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(pbs_git_result EQUAL 0 AND pbs_git_head)
    set(PBS_GIT_COMMIT "${pbs_git_head}")
  endif()
endif()
configure_file(src/git_commit.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/git_commit.cpp @ONLY)
target_sources(pbs_core PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/git_commit.cpp)
