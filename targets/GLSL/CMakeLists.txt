add_library(BRDFTargetGLSL STATIC GlslEmitter.cpp GlslGlue.cpp GlslTarget.cpp)
target_include_directories(BRDFTargetGLSL PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
target_link_libraries(BRDFTargetGLSL PUBLIC BRDFTargetCommon PRIVATE ${BRDF_FMT})
