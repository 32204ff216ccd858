# pbs::gui: the Qt 6 window. Sources are globbed from src/; headers with Q_OBJECT are in
# include/pbs/gui/ (AUTOMOC finds them because they are listed). Qt stays here: core and sim
# never see it. TextToSpeech and Charts are private: only gui/src uses them.
find_package(Qt6 6.4 REQUIRED COMPONENTS Widgets Charts TextToSpeech)

file(GLOB pbs_gui_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
file(GLOB pbs_gui_headers CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/include/pbs/gui/*.h
  ${CMAKE_CURRENT_SOURCE_DIR}/src/*.h)
add_library(pbs_gui STATIC ${pbs_gui_sources} ${pbs_gui_headers})
add_library(pbs::gui ALIAS pbs_gui)
set_target_properties(pbs_gui PROPERTIES AUTOMOC ON)
target_include_directories(pbs_gui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(pbs_gui PUBLIC pbs::core pbs::sim Qt6::Widgets
  PRIVATE Qt6::Charts Qt6::TextToSpeech)
# The Vision tab's client and the embedded match's camera server (optional, vision/).
if(TARGET pbs_vision)
  target_link_libraries(pbs_gui PRIVATE pbs::vision)
else()
  target_compile_definitions(pbs_gui PRIVATE PBS_VISION_MISSING="${PBS_VISION_MISSING}")
endif()
