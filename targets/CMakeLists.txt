add_subdirectory(Common)
add_subdirectory(GLSL)
add_subdirectory(HLSL)
add_subdirectory(CPP)
add_subdirectory(BRDFExplorer)
add_subdirectory(Unity)
add_subdirectory(Unreal)
add_subdirectory(ThreeJS)
add_subdirectory(WGSL)

# The registry links every target; tools link only this.
add_library(BRDFTargets STATIC TargetRegistry.cpp)
target_include_directories(BRDFTargets PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(BRDFTargets PUBLIC BRDFTargetGLSL BRDFTargetHLSL BRDFTargetCPP BRDFTargetBRDFExplorer
  BRDFTargetUnity BRDFTargetUnreal BRDFTargetThreeJS BRDFTargetWGSL)
