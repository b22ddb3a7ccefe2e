add_library(BRDFTargetThreeJS STATIC ThreeJsTarget.cpp ThreeJsModule.cpp)
target_link_libraries(BRDFTargetThreeJS PUBLIC BRDFTargetGLSL)
# ThreeJsModule.h, for the threejs-tsl target.
target_include_directories(BRDFTargetThreeJS PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
