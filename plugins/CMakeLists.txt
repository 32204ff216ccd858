# Built-in plugins that are not base maps: probability formulae, skills, tree conditions.
# Each is its own shared library with a manifest (what `pbs` loads) and is also compiled into
# pbs::plugins with PBS_PLUGIN_STATIC (what unit tests link).
add_custom_target(pbs_all_plugins ALL)
add_library(pbs_builtin_plugins OBJECT ${CMAKE_CURRENT_SOURCE_DIR}/builtin_plugins.cpp)
add_library(pbs::plugins ALIAS pbs_builtin_plugins)
target_link_libraries(pbs_builtin_plugins PUBLIC pbs::sdk)
target_compile_definitions(pbs_builtin_plugins PRIVATE PBS_PLUGIN_STATIC)

foreach(dir IN ITEMS formulas conditions skills)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
