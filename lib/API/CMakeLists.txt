# The public API (include/brdfc/): a facade over the libraries above, built
# static (libbrdfc.a, with the internal archives it needs) and shared
# (libbrdfc.so, self-contained).
set(BRDFC_API_SOURCES Compiler.cpp Diagnostics.cpp Module.cpp)
set(BRDFC_API_LIBRARIES BRDFDriver BRDFTargets)

add_library(brdfc STATIC ${BRDFC_API_SOURCES})
target_link_libraries(brdfc PUBLIC ${BRDFC_API_LIBRARIES})

add_library(brdfc_shared SHARED ${BRDFC_API_SOURCES})
target_link_libraries(brdfc_shared PRIVATE ${BRDFC_API_LIBRARIES})
set_target_properties(brdfc_shared PROPERTIES OUTPUT_NAME brdfc
                      VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})

# brdfc::runtime: the include path of <brdfc/runtime/cpp.h> alone, which a
# C++ header made with --runtime=include includes (targets/CPP/CMakeLists.txt
# writes it into the build tree's include/); brdf_add_shaders links it for cpp.
add_library(brdfc_runtime INTERFACE)
target_include_directories(brdfc_runtime INTERFACE $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
                           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(brdfc_runtime INTERFACE cxx_std_20)

foreach(library brdfc brdfc_shared)
  target_include_directories(${library} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
                             $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(${library} PUBLIC brdfc_runtime)
  target_compile_features(${library} PUBLIC cxx_std_20)
endforeach()
