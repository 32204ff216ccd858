# pbs_add_plugin(<target> SOURCES <files...> MANIFEST <file.json> [OUTPUT_DIRECTORY <dir>]
#                [NO_INSTALL])
#
# Builds one PBS plugin: a shared library (MODULE) against pbs::sdk with hidden visibility,
# with its JSON manifest copied next to it so the folder can be put on PBS_PLUGIN_PATH as it is.
# `cmake --install` puts both into <prefix>/lib/pbs/plugins, where an installed pbs finds them.
# The manifest's "library" must name the file this produces: lib<target>.so.
function(pbs_add_plugin target)
  cmake_parse_arguments(ARG "NO_INSTALL" "MANIFEST;OUTPUT_DIRECTORY" "SOURCES" ${ARGN})
  if(NOT ARG_SOURCES OR NOT ARG_MANIFEST)
    message(FATAL_ERROR "pbs_add_plugin(${target}): SOURCES and MANIFEST are required")
  endif()
  if(NOT ARG_OUTPUT_DIRECTORY)
    if(DEFINED PBS_PLUGIN_BUILD_DIR)
      set(ARG_OUTPUT_DIRECTORY ${PBS_PLUGIN_BUILD_DIR})
    else()
      set(ARG_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/plugins)
    endif()
  endif()
  get_filename_component(manifest ${ARG_MANIFEST} ABSOLUTE)
  get_filename_component(manifest_name ${ARG_MANIFEST} NAME)
  add_library(${target} MODULE ${ARG_SOURCES})
  target_link_libraries(${target} PRIVATE pbs::sdk)
  target_compile_features(${target} PRIVATE cxx_std_20)
  set_target_properties(${target} PROPERTIES
    PREFIX "lib"
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON
    LIBRARY_OUTPUT_DIRECTORY ${ARG_OUTPUT_DIRECTORY})
  add_custom_command(TARGET ${target} POST_BUILD
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${manifest} ${ARG_OUTPUT_DIRECTORY}/${manifest_name}
    VERBATIM)
  if(NOT ARG_NO_INSTALL)
    if(NOT DEFINED PBS_PLUGIN_INSTALL_DIR)
      set(PBS_PLUGIN_INSTALL_DIR lib/pbs/plugins)
    endif()
    install(TARGETS ${target} LIBRARY DESTINATION ${PBS_PLUGIN_INSTALL_DIR})
    install(FILES ${manifest} DESTINATION ${PBS_PLUGIN_INSTALL_DIR})
  endif()
endfunction()
