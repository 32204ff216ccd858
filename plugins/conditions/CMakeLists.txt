# Built-in `condition` plugins (decision-tree tests, seed Tables 6 and 7), one folder each:
# <name>/<name>.h documents the definition, <name>/<name>.cpp registers it, <name>/<name>.json is
# its manifest. Shared helpers are header-only in common.h.
file(GLOB condition_dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir IN LISTS condition_dirs)
  if(IS_DIRECTORY ${dir})
    get_filename_component(name ${dir} NAME)
    file(GLOB sources CONFIGURE_DEPENDS ${dir}/*.cpp)
    pbs_builtin_plugin(condition_${name} SOURCES ${sources} MANIFEST ${dir}/${name}.json
      STATIC_TARGET pbs_builtin_plugins)
  endif()
endforeach()
