# The `pbs` command: one file per subcommand. It links core only: the simulator's commands
# (match, sim) are in `pbs-simulator`, which `pbs` execs for them, so the base station
# (`pbs station`) never maps Simbody (tests/core/test_station.cpp checks its /proc/PID/maps).
add_executable(pbs
  pbs/main.cpp
  pbs/dispatch.cpp
  pbs/cmd_plugins.cpp
  pbs/cmd_eval.cpp
  pbs/cmd_station.cpp
  pbs/cmd_refbox.cpp
  pbs/cmd_replay.cpp
  pbs/cmd_log.cpp
  pbs/cmd_vision.cpp
  pbs/cmd_calibrate.cpp
)
target_link_libraries(pbs PRIVATE pbs::core)
add_executable(pbs-simulator
  pbs/simulator_main.cpp
  pbs/dispatch.cpp
  pbs/cmd_match.cpp
  pbs/cmd_sim.cpp
  pbs/cmd_tune.cpp
)
target_link_libraries(pbs-simulator PRIVATE pbs::core pbs::sim)
# `pbs tune` plays matches, so it is the simulator's too (tune/); without pagmo2 it says what
# was missing.
if(TARGET pbs_tune)
  target_link_libraries(pbs-simulator PRIVATE pbs::tune)
  if(PBS_TUNE_MPI)
    target_compile_definitions(pbs-simulator PRIVATE PBS_TUNE_MPI)
  endif()
else()
  target_compile_definitions(pbs-simulator PRIVATE PBS_TUNE_MISSING="${PBS_TUNE_MISSING}")
endif()
# `pbs vision` (a client, in `pbs`) and the cameras `pbs sim` serves (in `pbs-simulator`);
# without gRPC they say what was missing.
foreach(exe pbs pbs-simulator)
  if(TARGET pbs_vision)
    target_link_libraries(${exe} PRIVATE pbs::vision)
  else()
    target_compile_definitions(${exe} PRIVATE PBS_VISION_MISSING="${PBS_VISION_MISSING}")
  endif()
endforeach()
add_dependencies(pbs pbs-simulator pbs_all_plugins)
install(TARGETS pbs pbs-simulator RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# The base station window.
add_executable(pbs-gui pbs-gui/main.cpp)
target_link_libraries(pbs-gui PRIVATE pbs::gui pbs::core pbs::sim)
add_dependencies(pbs-gui pbs_all_plugins)
install(TARGETS pbs-gui RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
