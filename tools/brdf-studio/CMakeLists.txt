# brdf-studio (docs/studio.md): Qt 6 Widgets and QOpenGLWidget over the
# Qt-free session in lib/Studio. The window's classes are a library so the
# GUI tests (test/studio) drive the same code the tool runs.
set(CMAKE_AUTOMOC ON)
add_library(BRDFStudioGui STATIC FormulaEditor.cpp ParameterPanel.cpp StudioLaunch.cpp StudioWindow.cpp Viewport.cpp)
target_include_directories(BRDFStudioGui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# The system libGL provides the gl* entry points GlScene calls (never
# OSMesa's: the two cannot share a process).
target_link_libraries(BRDFStudioGui PUBLIC BRDFStudio BRDFPlot BRDFCheck Qt6::Widgets Qt6::OpenGL
                      Qt6::OpenGLWidgets Qt6::Concurrent OpenGL::GL)
add_executable(brdf-studio main.cpp)
target_link_libraries(brdf-studio PRIVATE BRDFStudioGui BRDFImport)
target_compile_definitions(BRDFStudioGui PUBLIC QT_NO_KEYWORDS) # Qt's emit macro would eat brdfc::Compiler::emit
