foreach(tool brdf-opt brdf-emit brdf-eval)
  add_executable(${tool} ${tool}/${tool}.cpp)
  target_link_libraries(${tool} PRIVATE BRDFDriver BRDFTargets)
endforeach()
