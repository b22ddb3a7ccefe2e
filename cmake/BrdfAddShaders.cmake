# brdf_add_shaders(<target> SOURCES a.brdf b.brdf... TARGETS glsl hlsl cpp...
#                  [OPT -O2] [PREFIX name] [OUTPUT_DIR dir])
#
# Compiles each BRDF for each target with brdf-emit at build time (again
# whenever that .brdf or brdf-emit changes, and only for that .brdf), adds
# the generated files to <target> as sources so they are made before it,
# puts OUTPUT_DIR on its include path (#include "a.h" for the C++ header),
# and sets <target>_BRDF_SHADERS in the caller's scope to every generated
# file, for install() or embedding. Each target writes what a scene writes
# per material: glsl a.frag and a.vert, hlsl a.ps.hlsl and a.vs.hlsl,
# cpp a.h, any other target a.<target>. OUTPUT_DIR defaults to
# ${CMAKE_CURRENT_BINARY_DIR}/brdf-shaders; PREFIX is brdf-emit's --prefix.
function(brdf_add_shaders target)
  cmake_parse_arguments(PARSE_ARGV 1 ARG "" "OPT;PREFIX;OUTPUT_DIR" "SOURCES;TARGETS")
  if(ARG_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "brdf_add_shaders: unknown arguments ${ARG_UNPARSED_ARGUMENTS}")
  endif()
  if(NOT ARG_SOURCES OR NOT ARG_TARGETS)
    message(FATAL_ERROR "brdf_add_shaders(${target}) needs SOURCES and TARGETS")
  endif()
  if(NOT ARG_OUTPUT_DIR)
    set(ARG_OUTPUT_DIR ${CMAKE_CURRENT_BINARY_DIR}/brdf-shaders)
  endif()
  # In the package the compiler is the imported brdfc::brdf-emit; in
  # brdfc's own build, the brdf-emit it builds.
  # A custom command depends on an imported executable through its file.
  if(TARGET brdfc::brdf-emit)
    set(emit brdfc::brdf-emit)
    set(emit_dependency $<TARGET_FILE:brdfc::brdf-emit>)
  else()
    set(emit brdf-emit)
    set(emit_dependency brdf-emit)
  endif()
  set(options)
  if(ARG_OPT)
    list(APPEND options ${ARG_OPT})
  endif()
  if(ARG_PREFIX)
    list(APPEND options --prefix=${ARG_PREFIX})
  endif()
  file(MAKE_DIRECTORY ${ARG_OUTPUT_DIR})
  set(generated)
  foreach(source IN LISTS ARG_SOURCES)
    get_filename_component(source ${source} ABSOLUTE)
    get_filename_component(stem ${source} NAME_WE)
    foreach(kind IN LISTS ARG_TARGETS)
      if(kind STREQUAL "glsl")
        set(outputs ${stem}.frag fragment ${stem}.vert vertex)
      elseif(kind STREQUAL "hlsl")
        set(outputs ${stem}.ps.hlsl fragment ${stem}.vs.hlsl vertex)
      elseif(kind STREQUAL "cpp")
        set(outputs ${stem}.h fragment)
      else()
        set(outputs ${stem}.${kind} fragment)
      endif()
      while(outputs)
        list(POP_FRONT outputs file stage)
        set(output ${ARG_OUTPUT_DIR}/${file})
        add_custom_command(OUTPUT ${output}
          COMMAND ${emit} --target=${kind} --stage=${stage} ${options} -o ${output} ${source}
          DEPENDS ${source} ${emit_dependency}
          COMMENT "brdf-emit --target=${kind} ${file}"
          VERBATIM)
        list(APPEND generated ${output})
      endwhile()
    endforeach()
  endforeach()
  target_sources(${target} PRIVATE ${generated})
  set_source_files_properties(${generated} PROPERTIES HEADER_FILE_ONLY ON)
  target_include_directories(${target} PRIVATE ${ARG_OUTPUT_DIR})
  set(${target}_BRDF_SHADERS ${generated} PARENT_SCOPE)
endfunction()
