# Built-in base maps, one plugin and manifest per folder. Each is a shared library (what `pbs`
# loads) and is also compiled into pbs::maps with PBS_PLUGIN_STATIC (what unit tests link).
add_library(pbs_builtin_maps OBJECT ${CMAKE_CURRENT_SOURCE_DIR}/builtin_maps.cpp)
add_library(pbs::maps ALIAS pbs_builtin_maps)
target_link_libraries(pbs_builtin_maps PUBLIC pbs::sdk)
target_compile_definitions(pbs_builtin_maps PRIVATE PBS_PLUGIN_STATIC)

file(GLOB map_dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir IN LISTS map_dirs)
  if(IS_DIRECTORY ${dir})
    get_filename_component(name ${dir} NAME)
    file(GLOB sources CONFIGURE_DEPENDS ${dir}/*.cpp)
    pbs_builtin_plugin(map_${name} SOURCES ${sources} MANIFEST ${dir}/${name}.json
      STATIC_TARGET pbs_builtin_maps)
  endif()
endforeach()
