# pbs::tune: `pbs tune`'s spec, match runners and CMA-ES search. It plays simulated matches, so
# it sits on pbs::sim; pagmo2 (CMA-ES) is included only from src/tuner.cpp and OpenMPI only from
# src/mpi_runner.cpp, so no header of core or sim sees either.
find_package(Pagmo QUIET)
if(NOT Pagmo_FOUND)
  set(PBS_TUNE_MISSING "pbs tune needs pagmo2 (Debian: libpagmo-dev), not found at build time"
    PARENT_SCOPE)
  message(STATUS "pagmo2 not found: pbs tune is left out (install libpagmo-dev)")
  return()
endif()

add_library(pbs_tune STATIC src/spec.cpp src/evaluate.cpp src/tuner.cpp)
add_library(pbs::tune ALIAS pbs_tune)
target_include_directories(pbs_tune PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(pbs_tune PUBLIC pbs::sim pbs::core Threads::Threads PRIVATE Pagmo::pagmo)
