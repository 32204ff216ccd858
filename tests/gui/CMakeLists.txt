# The GUI's suites: their own executable (Qt), run on the offscreen platform; one of them runs
# again under a real X server (Xvfb) to catch what offscreen hides.
find_package(Qt6 6.4 REQUIRED COMPONENTS Test Widgets TextToSpeech)
file(GLOB gui_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(pbs_gui_tests ${gui_test_sources})
set_target_properties(pbs_gui_tests PROPERTIES AUTOMOC ON)
target_link_libraries(pbs_gui_tests PRIVATE pbs::gui pbs::sim pbs::core Qt6::Test Qt6::Widgets
  Qt6::TextToSpeech
  GTest::gtest GTest::gmock)
target_include_directories(pbs_gui_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests)
if(TARGET pbs_vision)
  target_link_libraries(pbs_gui_tests PRIVATE pbs::vision)  # the Vision tab's tests, real gRPC
endif()
target_compile_definitions(pbs_gui_tests PRIVATE
  PBS_TEST_DATA_DIR="${CMAKE_SOURCE_DIR}/tests/data"
  PBS_TEST_PLUGIN_DIR="${CMAKE_BINARY_DIR}/tests/plugins"
  PBS_BUILD_PLUGIN_DIR="${PBS_PLUGIN_BUILD_DIR}"
  PBS_BUILD_BIN_DIR="${CMAKE_BINARY_DIR}/bin"
  PBS_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(pbs_gui_tests pbs_all_plugins pbs_test_plugins pbs pbs-gui)
gtest_discover_tests(pbs_gui_tests DISCOVERY_TIMEOUT 60
  PROPERTIES TIMEOUT 300 ENVIRONMENT "QT_QPA_PLATFORM=offscreen;TEST_TMPDIR=${PBS_TEST_TMPDIR}"
    FIXTURES_REQUIRED pbs_test_tmpdir)

find_program(PBS_XVFB_RUN xvfb-run)
if(PBS_XVFB_RUN)
  add_test(NAME gui_under_xvfb
    COMMAND ${PBS_XVFB_RUN} -a -s "-screen 0 1920x1080x24"
      ${CMAKE_COMMAND} -E env QT_QPA_PLATFORM=xcb TEST_TMPDIR=${PBS_TEST_TMPDIR}
        $<TARGET_FILE:pbs_gui_tests>
      --gtest_filter=GuiWindow.*)
  set_tests_properties(gui_under_xvfb PROPERTIES TIMEOUT 300 FIXTURES_REQUIRED pbs_test_tmpdir)
endif()
