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

# MPI (OpenMPI: libopenmpi-dev, openmpi-bin) for `mpirun ... pbs tune` / `srun pbs tune`.
# PBS_MPI=AUTO uses it when found, ON requires it, OFF leaves it out.
set(PBS_MPI AUTO CACHE STRING "MPI for pbs tune across machines: AUTO, ON or OFF")
set_property(CACHE PBS_MPI PROPERTY STRINGS AUTO ON OFF)
set(PBS_TUNE_MPI OFF PARENT_SCOPE)
if(NOT PBS_MPI STREQUAL "OFF")
  find_package(MPI COMPONENTS CXX)
  if(MPI_CXX_FOUND)
    target_sources(pbs_tune PRIVATE src/mpi_runner.cpp)
    target_link_libraries(pbs_tune PRIVATE MPI::MPI_CXX)
    set(PBS_TUNE_MPI ON PARENT_SCOPE)
    find_program(PBS_MPIEXEC NAMES mpirun mpiexec)
    set(PBS_MPIEXEC ${PBS_MPIEXEC} PARENT_SCOPE)
  elseif(PBS_MPI STREQUAL "ON")
    message(FATAL_ERROR "PBS_MPI=ON but no MPI for C++ was found: install libopenmpi-dev and "
      "openmpi-bin (scripts/setup.sh), or configure with -DPBS_MPI=AUTO or OFF")
  else()
    message(STATUS "MPI not found: pbs tune runs on one machine only (--jobs N); install "
      "libopenmpi-dev openmpi-bin for mpirun/srun")
  endif()
endif()
