# Built-in plugins that are not base maps: probability formulae, skills, tree conditions.
# Each is its own shared library with a manifest (what `pbs` loads) and is also compiled into
# pbs::plugins with its entry point renamed (what unit tests link; cmake/PbsBuiltinPlugins.cmake).
add_custom_target(pbs_all_plugins ALL)
add_library(pbs_builtin_plugins OBJECT)
add_library(pbs::plugins ALIAS pbs_builtin_plugins)
target_link_libraries(pbs_builtin_plugins PUBLIC pbs::sdk PRIVATE pbs::core)

foreach(dir IN ITEMS formulas conditions skills)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
pbs_static_plugin_registry(pbs_builtin_plugins)
