# Built-in base maps, one plugin and manifest per folder. Each is a shared library (what `pbs`
# loads) and is also compiled into pbs::maps with its entry point renamed (what unit tests link;
# cmake/PbsBuiltinPlugins.cmake).
add_library(pbs_builtin_maps OBJECT)
add_library(pbs::maps ALIAS pbs_builtin_maps)
target_link_libraries(pbs_builtin_maps PUBLIC pbs::sdk PRIVATE pbs::core)

file(GLOB map_dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir IN LISTS map_dirs)
  if(IS_DIRECTORY ${dir})
    get_filename_component(name ${dir} NAME)
    file(GLOB sources CONFIGURE_DEPENDS ${dir}/*.cpp)
    pbs_builtin_plugin(map_${name} SOURCES ${sources} MANIFEST ${dir}/${name}.json
      STATIC_TARGET pbs_builtin_maps)
  endif()
endforeach()
pbs_static_plugin_registry(pbs_builtin_maps)
