# The plugin SDK: headers only, the one thing a plugin author includes.
add_library(pbs_sdk INTERFACE)
add_library(pbs::sdk ALIAS pbs_sdk)
target_include_directories(pbs_sdk INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(pbs_sdk INTERFACE cxx_std_20)
target_link_libraries(pbs_sdk INTERFACE $<BUILD_INTERFACE:pbs_warnings>)
set_target_properties(pbs_sdk PROPERTIES EXPORT_NAME sdk)
install(TARGETS pbs_sdk EXPORT pbsTargets)
install(DIRECTORY include/pbs/sdk DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/pbs)
