# brdf_add_shaders(<target> SOURCES a.brdf b.brdf... TARGETS glsl hlsl cpp...
#                  [OPT -O2] [PREFIX name] [OUTPUT_DIR dir])
#
# Compiles each BRDF for each target with brdf-emit at build time (again
# whenever that .brdf or brdf-emit changes, and only for that .brdf), adds
# the generated files to <target> as sources so they are made before it,
# puts OUTPUT_DIR on its include path (#include "a.h" for the C++ header;
# for cpp also brdfc::runtime, the path of <brdfc/runtime/cpp.h> that a
# --runtime=include header needs),
# and sets <target>_BRDF_SHADERS in the caller's scope to every generated
# file, for install() or embedding. Each target writes what a scene writes
# per material, as brdf-emit --list-outputs --target=T says: glsl a.frag
# and a.vert, hlsl a.ps.hlsl and a.vs.hlsl, cpp a.h, unity a.hlsl, unreal
# a.ush and a.custom-node.hlsl, any other target a.<target>. OUTPUT_DIR defaults to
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
  # The compiler is the package's imported brdfc::brdf-emit. It is asked at
  # configure time which files each target writes (brdf-emit
  # --list-outputs), so this function holds no table of its own; a custom
  # command depends on an imported executable through its file.
  if(NOT TARGET brdfc::brdf-emit)
    message(FATAL_ERROR "brdf_add_shaders needs the installed brdfc package: find_package(brdfc CONFIG REQUIRED)")
  endif()
  get_target_property(emit brdfc::brdf-emit LOCATION)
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
      if(NOT DEFINED _brdf_outputs_${kind})
        execute_process(COMMAND ${emit} --list-outputs --target=${kind}
                        OUTPUT_VARIABLE listed ERROR_VARIABLE problem RESULT_VARIABLE status)
        if(NOT status EQUAL 0)
          message(FATAL_ERROR "brdf_add_shaders(${target}): ${problem}")
        endif()
        string(REPLACE "\n" ";" listed "${listed}")
        set(_brdf_outputs_${kind} ${listed})
      endif()
      foreach(line IN LISTS _brdf_outputs_${kind})
        if(line STREQUAL "")
          continue()
        endif()
        # "<suffix>\t<options>", the suffix after the BRDF's file stem.
        string(REPLACE "\t" ";" fields "${line}")
        list(GET fields 0 suffix)
        list(GET fields 1 emit_options)
        separate_arguments(emit_options UNIX_COMMAND "${emit_options}")
        set(output ${ARG_OUTPUT_DIR}/${stem}${suffix})
        add_custom_command(OUTPUT ${output}
          COMMAND brdfc::brdf-emit --target=${kind} ${emit_options} ${options} -o ${output} ${source}
          DEPENDS ${source} ${emit}
          COMMENT "brdf-emit --target=${kind} ${stem}${suffix}"
          VERBATIM)
        list(APPEND generated ${output})
      endforeach()
    endforeach()
  endforeach()
  target_sources(${target} PRIVATE ${generated})
  set_source_files_properties(${generated} PROPERTIES HEADER_FILE_ONLY ON)
  target_include_directories(${target} PRIVATE ${ARG_OUTPUT_DIR})
  if("cpp" IN_LIST ARG_TARGETS) # for headers made with --runtime=include
    target_link_libraries(${target} PRIVATE brdfc::runtime)
  endif()
  set(${target}_BRDF_SHADERS ${generated} PARENT_SCOPE)
endfunction()
