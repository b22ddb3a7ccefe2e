# What `cmake --install` writes: the tools, libbrdfc (static and shared)
# with the archives the static one needs, the public headers, the Python
# module, the CMake package (brdfcConfig.cmake, brdf_add_shaders), a
# pkg-config file, the docs and the examples. `cpack -G DEB` packs it.
include(CMakePackageConfigHelpers)

set(BRDF_CMAKE_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/brdfc)
set(BRDF_PYTHON_INSTALL_DIR lib/python3/dist-packages CACHE STRING
    "where the brdfc Python module goes, relative to the prefix (Debian's dist-packages by default)")

# The internal archives libbrdfc.a links (libbrdfc.so holds them already).
set(BRDF_INTERNAL_LIBRARIES BRDFSupport BRDFIR BRDFAnalysis BRDFFrontend BRDFTransforms BRDFEval BRDFDriver
    ${BRDF_TARGET_LIBRARIES} BRDFTargets) # the targets' libraries: targets/CMakeLists.txt finds them

install(TARGETS ${BRDF_TOOLS} EXPORT brdfcTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT tools)
install(TARGETS brdfc_shared EXPORT brdfcTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT library)
install(TARGETS brdfc ${BRDF_INTERNAL_LIBRARIES} EXPORT brdfcTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}/brdfc COMPONENT library)
install(DIRECTORY include/brdf include/brdfc DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT library)
if(BRDF_HAVE_PYTHON)
  install(TARGETS brdfc_python LIBRARY DESTINATION ${BRDF_PYTHON_INSTALL_DIR} COMPONENT python)
endif()

# brdfc::brdfc is the shared library; brdfc::brdfc_static the archive.
set_target_properties(brdfc_shared PROPERTIES EXPORT_NAME brdfc)
set_target_properties(brdfc PROPERTIES EXPORT_NAME brdfc_static)
install(EXPORT brdfcTargets NAMESPACE brdfc:: DESTINATION ${BRDF_CMAKE_INSTALL_DIR} COMPONENT library)
configure_package_config_file(cmake/brdfcConfig.cmake.in ${PROJECT_BINARY_DIR}/brdfcConfig.cmake
                              INSTALL_DESTINATION ${BRDF_CMAKE_INSTALL_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/brdfcConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/brdfcConfig.cmake ${PROJECT_BINARY_DIR}/brdfcConfigVersion.cmake
              cmake/BrdfAddShaders.cmake
        DESTINATION ${BRDF_CMAKE_INSTALL_DIR} COMPONENT library)

string(REGEX REPLACE "[^/]+" ".." BRDF_PC_UP "${CMAKE_INSTALL_LIBDIR}/pkgconfig")
configure_file(cmake/brdfc.pc.in ${PROJECT_BINARY_DIR}/brdfc.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/brdfc.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig COMPONENT library)

install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR} COMPONENT docs)
install(FILES README.md DESTINATION ${CMAKE_INSTALL_DOCDIR} COMPONENT docs)
install(DIRECTORY examples/ DESTINATION ${CMAKE_INSTALL_DATADIR}/brdfc/examples COMPONENT docs)

set(CPACK_PACKAGE_NAME brdfc)
set(CPACK_PACKAGE_VENDOR "brdfc")
set(CPACK_PACKAGE_CONTACT "brdfc maintainers <brdfc@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "compiler for analytic BRDFs: GLSL, HLSL and C++ from one formula")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_SECTION devel)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
include(CPack)
