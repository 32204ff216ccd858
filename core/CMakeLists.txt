# pbs::core: the runtime. Neither Qt nor Simbody may appear here. Every .cpp under src/ is part
# of it; the few that include Boost.Asio or Boost.DLL keep those headers to themselves.
file(GLOB_RECURSE core_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(pbs_core STATIC ${core_sources})
add_library(pbs::core ALIAS pbs_core)
target_include_directories(pbs_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(pbs_core PUBLIC pbs::sdk nlohmann_json::nlohmann_json
  PRIVATE Boost::headers ${CMAKE_DL_LIBS} Threads::Threads)
target_compile_definitions(pbs_core PUBLIC PBS_VERSION="${PROJECT_VERSION}")
