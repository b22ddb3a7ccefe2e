# Every folder here except Common is one target (docs/design.md): its
# CMakeLists.txt defines the library BRDFTarget<folder>, and its factory has
# a line in Targets.def. Folders are found, not listed, so a new target is
# its folder and that one line.
add_subdirectory(Common)
file(GLOB target_lists RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/CMakeLists.txt)
set(target_libraries)
foreach(list_file ${target_lists})
  get_filename_component(folder ${list_file} DIRECTORY)
  if(NOT folder STREQUAL "Common")
    add_subdirectory(${folder})
    list(APPEND target_libraries BRDFTarget${folder})
  endif()
endforeach()
# For cmake/Install.cmake, which exports them with the library.
set(BRDF_TARGET_LIBRARIES BRDFTargetCommon ${target_libraries} PARENT_SCOPE)

# The registry links every target; tools link only this.
add_library(BRDFTargets STATIC TargetRegistry.cpp)
target_include_directories(BRDFTargets PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(BRDFTargets PUBLIC ${target_libraries})
