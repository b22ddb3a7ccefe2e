add_library(BRDFTargetWGSL STATIC WgslEmitter.cpp WgslTarget.cpp)
target_include_directories(BRDFTargetWGSL PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
target_link_libraries(BRDFTargetWGSL PUBLIC BRDFTargetCommon PRIVATE ${BRDF_FMT})
