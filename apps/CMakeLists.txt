# The `pbs` command: one executable, one file per subcommand.
add_executable(pbs
  pbs/main.cpp
  pbs/cmd_plugins.cpp
  pbs/cmd_eval.cpp
  pbs/cmd_match.cpp
  pbs/cmd_station.cpp
  pbs/cmd_sim.cpp
  pbs/cmd_refbox.cpp
  pbs/cmd_replay.cpp
  pbs/cmd_log.cpp
  pbs/cmd_vision.cpp
  pbs/cmd_calibrate.cpp
)
target_link_libraries(pbs PRIVATE pbs::core pbs::sim)
# `pbs vision` and the cameras `pbs sim` serves; without gRPC they say what was missing.
if(TARGET pbs_vision)
  target_link_libraries(pbs PRIVATE pbs::vision)
else()
  target_compile_definitions(pbs PRIVATE PBS_VISION_MISSING="${PBS_VISION_MISSING}")
endif()
add_dependencies(pbs pbs_all_plugins)
install(TARGETS pbs RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# The base station window.
add_executable(pbs-gui pbs-gui/main.cpp)
target_link_libraries(pbs-gui PRIVATE pbs::gui pbs::core pbs::sim)
add_dependencies(pbs-gui pbs_all_plugins)
install(TARGETS pbs-gui RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
