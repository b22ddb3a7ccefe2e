# The renderer: OSMesa for OpenGL without a GPU or display, tinyobjloader
# for OBJ meshes, stb_image_write for PNG (found in cmake/OptionalComponents.cmake).
add_library(BRDFRender STATIC Camera.cpp CpuRenderer.cpp GlRenderer.cpp Image.cpp Mesh.cpp)
target_link_libraries(BRDFRender PUBLIC BRDFEval BRDFTargets BRDFSupport ${OSMESA_LIBRARY} ${TINYOBJLOADER_LIBRARY}
                      nlohmann_json::nlohmann_json)
# stb's implementation is third-party code: its warnings are not ours.
set_source_files_properties(Image.cpp PROPERTIES COMPILE_OPTIONS "-Wno-missing-field-initializers;-Wno-sign-compare")
