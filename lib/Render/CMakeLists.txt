# The renderer: tinyobjloader for OBJ meshes, stb_image_write for PNG
# (found in cmake/OptionalComponents.cmake). BRDFRenderCore draws in
# whatever OpenGL context is current and leaves the gl* symbols to the
# program: OSMesa's for brdf-render (BRDFRender), the system libGL for
# brdf-studio, which cannot have both in one process.
add_library(BRDFRenderCore STATIC Camera.cpp CpuRenderer.cpp GlScene.cpp GlslProgram.cpp Image.cpp Mesh.cpp
  RenderCommandLine.cpp)
target_link_libraries(BRDFRenderCore PUBLIC BRDFEval BRDFDriver BRDFTargets BRDFSupport ${TINYOBJLOADER_LIBRARY}
                      nlohmann_json::nlohmann_json)
add_library(BRDFRender STATIC GlRenderer.cpp)
target_link_libraries(BRDFRender PUBLIC BRDFRenderCore ${OSMESA_LIBRARY})
# stb's implementation is third-party code: its warnings are not ours.
set_source_files_properties(Image.cpp PROPERTIES COMPILE_OPTIONS "-Wno-missing-field-initializers;-Wno-sign-compare")
