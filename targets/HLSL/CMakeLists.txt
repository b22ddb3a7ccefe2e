add_library(BRDFTargetHLSL STATIC HlslEmitter.cpp HlslTarget.cpp NodeFunction.cpp)
target_include_directories(BRDFTargetHLSL PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
target_link_libraries(BRDFTargetHLSL PUBLIC BRDFTargetCommon PRIVATE ${BRDF_FMT})
