# The built-in skills of seed Table 4, one plugin each.
foreach(skill stop move attack kick receive cover defend control)
  pbs_builtin_plugin(skill_${skill} SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/${skill}.cpp
    MANIFEST ${CMAKE_CURRENT_SOURCE_DIR}/${skill}.json STATIC_TARGET pbs_builtin_plugins)
endforeach()
