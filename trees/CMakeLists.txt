# The decision trees (JSON) and their schema. Data only: pbs::trees carries where they live.
add_library(pbs_trees INTERFACE)
add_library(pbs::trees ALIAS pbs_trees)
target_compile_definitions(pbs_trees INTERFACE PBS_SOURCE_TREES_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
