# pbs::core: the runtime. Neither Qt nor Simbody may appear here.
add_library(pbs_core STATIC
  src/error.cpp
  src/json.cpp
  src/cli.cpp
  src/world_json.cpp
  src/config.cpp
  src/plugin_host.cpp
  src/plugin_library.cpp
  src/heat_map.cpp
  src/positioning.cpp
  src/png.cpp
  src/map_export.cpp
  src/map_weights.cpp
  src/eval_maps.cpp
)
add_library(pbs::core ALIAS pbs_core)
target_include_directories(pbs_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(pbs_core PUBLIC pbs::sdk nlohmann_json::nlohmann_json
  PRIVATE Boost::headers ${CMAKE_DL_LIBS} Threads::Threads)
target_compile_definitions(pbs_core PUBLIC PBS_VERSION="${PROJECT_VERSION}")
# The heat-map passes must vectorise: their max reductions need finite math (they hold no NaN
# or infinity by construction; "none" is the lowest finite float).
set_source_files_properties(src/heat_map.cpp src/positioning.cpp PROPERTIES COMPILE_OPTIONS
  "-fno-math-errno;-ffinite-math-only;-fno-signed-zeros;-fno-trapping-math")
