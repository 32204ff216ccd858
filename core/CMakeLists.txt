# pbs::core: the runtime. Neither Qt nor Simbody may appear here.
add_library(pbs_core STATIC
  src/error.cpp
  src/json.cpp
  src/cli.cpp
  src/world_json.cpp
  src/config.cpp
  src/plugin_host.cpp
  src/plugin_library.cpp
  src/link/codec.cpp
  src/link/native_codec.cpp
  src/link/lar_text_codec.cpp
  src/link/network_config.cpp
  src/link/memory_transport.cpp
  src/link/fault_transport.cpp
  src/link/udp_transport.cpp
  src/link/sequence_tracker.cpp
  src/link/robot_link.cpp
  src/link/robot_side.cpp
)
add_library(pbs::core ALIAS pbs_core)
target_include_directories(pbs_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(pbs_core PUBLIC pbs::sdk nlohmann_json::nlohmann_json
  PRIVATE Boost::headers ${CMAKE_DL_LIBS} Threads::Threads)
target_compile_definitions(pbs_core PUBLIC PBS_VERSION="${PROJECT_VERSION}")
