# What `cmake --install` writes: the tools, libbrdfc (static and shared)
# with the archives the static one needs, the public headers, the Python
# module, the CMake package (brdfcConfig.cmake, brdf_add_shaders), a
# pkg-config file, the docs and the examples. `cpack -G DEB` packs it.
include(CMakePackageConfigHelpers)

set(BRDF_CMAKE_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/brdfc)
set(BRDF_PYTHON_INSTALL_DIR "" CACHE STRING
    "where the brdfc Python module goes, relative to the prefix; empty: a site directory under the install \
prefix that the configured interpreter searches (cmake/python-site-dir.py)")
option(BRDF_INSTALL_DEBUG_INFO "cmake --install and the .deb keep the debug information (default: stripped)" OFF)

# Installed files are stripped unless asked otherwise: the RelWithDebInfo
# tools are 462 MB with their debug information. `cmake --install --strip`
# asks for it explicitly; this makes it the default (the build type's
# -O2 -DNDEBUG code is what a Release build runs, less the symbols).
if(NOT BRDF_INSTALL_DEBUG_INFO)
  install(CODE "if(NOT DEFINED CMAKE_INSTALL_DO_STRIP)\n  set(CMAKE_INSTALL_DO_STRIP 1)\nendif()" ALL_COMPONENTS)
  set(CPACK_STRIP_FILES ON)
endif()

# The internal archives libbrdfc.a links (libbrdfc.so holds them already).
set(BRDF_INTERNAL_LIBRARIES BRDFSupport BRDFIR BRDFAnalysis BRDFFrontend BRDFTransforms BRDFEval BRDFSampling BRDFDriver
    ${BRDF_TARGET_LIBRARIES} BRDFTargets) # the targets' libraries: targets/CMakeLists.txt finds them

install(TARGETS ${BRDF_TOOLS} EXPORT brdfcTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT tools)
install(TARGETS brdfc_shared EXPORT brdfcTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT library)
install(TARGETS brdfc ${BRDF_INTERNAL_LIBRARIES} EXPORT brdfcTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}/brdfc COMPONENT library)
install(TARGETS brdfc_runtime EXPORT brdfcTargets COMPONENT library)
# CMake strips executables and shared libraries, not archives: their debug
# sections are 95 of the install's 135 MB.
install(CODE "
  if(CMAKE_INSTALL_DO_STRIP)
    file(GLOB brdf_archives \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR}/brdfc/*.a\")
    foreach(archive IN LISTS brdf_archives)
      execute_process(COMMAND \"${CMAKE_STRIP}\" --strip-debug \"\${archive}\")
    endforeach()
  endif()" COMPONENT library)
# Only the public API: include/brdf/ is the compiler's own, which may change
# in any release (docs/api.md).
install(DIRECTORY include/brdfc DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT library)
# The C++ runtime header, made from targets/CPP/*.inc at configure time.
install(FILES ${PROJECT_BINARY_DIR}/include/brdfc/runtime/cpp.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/brdfc/runtime
        COMPONENT library)
if(BRDF_HAVE_PYTHON AND BRDF_PYTHON_INSTALL_DIR)
  install(TARGETS brdfc_python LIBRARY DESTINATION ${BRDF_PYTHON_INSTALL_DIR} COMPONENT python)
elseif(BRDF_HAVE_PYTHON)
  # Where the configured interpreter finds it under the prefix given at
  # install time (cmake --install --prefix P, or the .deb's /usr).
  execute_process(COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/cmake/python-site-dir.py ${CMAKE_INSTALL_PREFIX}
                  OUTPUT_VARIABLE BRDF_PYTHON_SITE_DIR OUTPUT_STRIP_TRAILING_WHITESPACE)
  message(STATUS "brdfc: the Python module installs for ${Python3_EXECUTABLE} into "
                 "${CMAKE_INSTALL_PREFIX}/${BRDF_PYTHON_SITE_DIR} (another --prefix: the site directory "
                 "that interpreter searches under it)")
  install(CODE "
    execute_process(COMMAND \"${Python3_EXECUTABLE}\" \"${PROJECT_SOURCE_DIR}/cmake/python-site-dir.py\"
                            \"\${CMAKE_INSTALL_PREFIX}\"
                    OUTPUT_VARIABLE brdf_site OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE brdf_site_status)
    if(NOT brdf_site_status EQUAL 0 OR brdf_site STREQUAL \"\")
      message(FATAL_ERROR \"brdfc: ${Python3_EXECUTABLE} could not name a site directory under \${CMAKE_INSTALL_PREFIX}\")
    endif()
    message(STATUS \"brdfc: the Python module for ${Python3_EXECUTABLE}: \${CMAKE_INSTALL_PREFIX}/\${brdf_site}\")
    file(INSTALL \"$<TARGET_FILE:brdfc_python>\" DESTINATION \"\${CMAKE_INSTALL_PREFIX}/\${brdf_site}\")
    if(CMAKE_INSTALL_DO_STRIP)
      execute_process(COMMAND \"${CMAKE_STRIP}\" \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/\${brdf_site}/$<TARGET_FILE_NAME:brdfc_python>\")
    endif()" COMPONENT python)
endif()

# brdfc::brdfc is the shared library; brdfc::brdfc_static the archive.
set_target_properties(brdfc_shared PROPERTIES EXPORT_NAME brdfc)
set_target_properties(brdfc PROPERTIES EXPORT_NAME brdfc_static)
set_target_properties(brdfc_runtime PROPERTIES EXPORT_NAME runtime)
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
