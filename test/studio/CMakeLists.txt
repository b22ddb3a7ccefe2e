# brdf-studio's tests (docs/studio.md): the Qt-free logic with Catch2, and
# the window with QTest under a virtual X server.
add_executable(brdf-studio-logic-tests StudioLogicTests.cpp ../unit/main.cpp)
target_link_libraries(brdf-studio-logic-tests PRIVATE BRDFStudio Catch2::Catch2)
catch_discover_tests(brdf-studio-logic-tests TEST_PREFIX "studio: ")

if(BRDF_HAVE_STUDIO)
  set(CMAKE_AUTOMOC ON)
  add_executable(brdf-studio-gui-tests StudioGuiTests.cpp)
  target_link_libraries(brdf-studio-gui-tests PRIVATE BRDFStudioGui Qt6::Test)
  target_compile_definitions(brdf-studio-gui-tests PRIVATE BRDF_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                             BRDF_TOOLS_DIR="${PROJECT_BINARY_DIR}/bin")
  add_dependencies(brdf-studio-gui-tests brdf-render)
  add_test(NAME studio-gui COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/run-gui-tests.sh $<TARGET_FILE:brdf-studio-gui-tests>)
  set_tests_properties(studio-gui PROPERTIES SKIP_RETURN_CODE 77 ENVIRONMENT "QT_QPA_PLATFORM=xcb")
else()
  add_test(NAME studio-gui COMMAND sh -c "echo 'brdf-studio GUI tests skipped: brdf-studio was not built (Qt 6 not found: qt6-base-dev)'; exit 77")
  set_tests_properties(studio-gui PROPERTIES SKIP_RETURN_CODE 77)
endif()
