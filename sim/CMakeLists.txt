# pbs::sim: the Simbody world, robot perception and the robot side of the skills. Simbody is
# linked privately and only included from src/ball_physics.cpp, so nothing that includes
# pbs/sim/*.h sees it. Simbody 3.7's headers do not compile as C++20, so that one file is
# built as C++17 in an object library of its own (its header is plain C++17 too).
find_package(Simbody 3.7 REQUIRED CONFIG)

add_library(pbs_sim_simbody OBJECT src/ball_physics.cpp)
set_target_properties(pbs_sim_simbody PROPERTIES CXX_STANDARD 17)
target_link_libraries(pbs_sim_simbody PRIVATE SimTKsimbody pbs_warnings)

add_library(pbs_sim STATIC
  src/sim_world.cpp
  src/perception.cpp
  src/robot_runner.cpp
  src/referee.cpp
  src/match.cpp
  src/opponents.cpp
  src/sim_session.cpp
  src/camera.cpp
  src/camera_render.cpp
  $<TARGET_OBJECTS:pbs_sim_simbody>
)
add_library(pbs::sim ALIAS pbs_sim)
target_include_directories(pbs_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(pbs_sim PUBLIC pbs::core pbs::vision_api PRIVATE SimTKsimbody)

# The `sim` backend plugin: the world in-process for the GUI and tests. It carries its own copy
# of pbs::sim, core and the built-in skills (static libraries' symbols kept private).
pbs_add_plugin(pbs_backend_sim SOURCES plugin/sim_backend.cpp MANIFEST plugin/sim.json)
target_link_libraries(pbs_backend_sim PRIVATE pbs_sim pbs_builtin_plugins)
target_link_options(pbs_backend_sim PRIVATE -Wl,--exclude-libs,ALL)
add_dependencies(pbs_all_plugins pbs_backend_sim)
