# Built-in probability formulae (seed 7.5.1), one plugin per folder: the folder's .cpp files and
# its <name>.json manifest. A folder with a manifest and no sources is a variant: a manifest that
# reuses another formula's library with other parameter defaults, copied next to the libraries.
file(GLOB formula_dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir IN LISTS formula_dirs)
  if(NOT IS_DIRECTORY ${dir})
    continue()
  endif()
  get_filename_component(name ${dir} NAME)
  set(manifest ${dir}/${name}.json)
  file(GLOB sources CONFIGURE_DEPENDS ${dir}/*.cpp)
  if(sources)
    pbs_builtin_plugin(${name} SOURCES ${sources} MANIFEST ${manifest}
      STATIC_TARGET pbs_builtin_plugins)
  else()
    set(copied ${PBS_PLUGIN_BUILD_DIR}/${name}.json)
    add_custom_command(OUTPUT ${copied}
      COMMAND ${CMAKE_COMMAND} -E copy_if_different ${manifest} ${copied}
      DEPENDS ${manifest} VERBATIM)
    add_custom_target(pbs_manifest_${name} DEPENDS ${copied})
    add_dependencies(pbs_all_plugins pbs_manifest_${name})
    install(FILES ${manifest} DESTINATION ${PBS_PLUGIN_INSTALL_DIR})
  endif()
endforeach()
