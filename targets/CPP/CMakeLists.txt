add_library(BRDFTargetCPP STATIC CppTarget.cpp)
target_include_directories(BRDFTargetCPP PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
target_link_libraries(BRDFTargetCPP PUBLIC BRDFTargetCommon)
