# The three.js target and the web viewer in a real browser (web/test):
# headless Chromium, three.js and lil-gui from web/node_modules. Each test
# exits 77 (ctest: skipped, with its message) where node, Chromium or
# web/node_modules is missing; it never passes without the browser.
find_program(NODE_EXECUTABLE NAMES node nodejs)
set(BRDF_WEB_TESTS browser-threejs-render browser-threejs-tsl-render browser-viewer)
if(NOT NODE_EXECUTABLE OR NOT BRDF_HAVE_RENDER)
  foreach(name ${BRDF_WEB_TESTS})
    add_test(NAME ${name} COMMAND sh -c "echo 'SKIP: needs node (apt-get install nodejs) and brdf-render (OSMesa)'; exit 77")
  endforeach()
else()
  # Every example against brdf-render (PSNR >= 35 dB); every example at -O0
  # and -O2 compiled and drawn in WebGL2; three.js's shader prefix as the
  # glslang test (test/Targets/ThreeJS) assumes it.
  add_test(NAME browser-threejs-render
    COMMAND ${NODE_EXECUTABLE} ${PROJECT_SOURCE_DIR}/web/test/threejs-render.mjs ${PROJECT_BINARY_DIR}
            ${CMAKE_CURRENT_BINARY_DIR}/threejs-render ${PROJECT_SOURCE_DIR}/examples --compare all)
  # The threejs-tsl target with three.js's WebGPURenderer on WebGPU: every
  # example, and three BRDFs from outside examples/ (every operation, trig
  # included; a Beckmann lobe named like a helper; names JavaScript and TSL
  # reserve, a sign-correct pow), against brdf-render
  # (PSNR >= 35 dB); every example at -O0 and -O2 compiled and drawn on
  # WebGPU, and at -O2 on its WebGL 2 backend. Skipped without a WebGPU adapter.
  add_test(NAME browser-threejs-tsl-render
    COMMAND ${NODE_EXECUTABLE} ${PROJECT_SOURCE_DIR}/web/test/tsl-render.mjs ${PROJECT_BINARY_DIR}
            ${CMAKE_CURRENT_BINARY_DIR}/threejs-tsl-render ${PROJECT_SOURCE_DIR}/examples --compare all
            --compare ${PROJECT_SOURCE_DIR}/test/Targets/GLSL/Inputs/every-operation.brdf
            --compare ${PROJECT_SOURCE_DIR}/test/godot/Inputs/beckmann-named-fresnel.brdf
            --compare ${PROJECT_SOURCE_DIR}/test/Targets/TSL/Inputs/javascript-names.brdf)
  set_tests_properties(browser-threejs-tsl-render PROPERTIES RESOURCE_LOCK chromium)
  # The viewer: load a module, move a slider, compare with the interpreter.
  add_test(NAME browser-viewer
    COMMAND ${NODE_EXECUTABLE} ${PROJECT_SOURCE_DIR}/web/test/viewer.mjs ${PROJECT_BINARY_DIR}
            ${CMAKE_CURRENT_BINARY_DIR}/viewer ${PROJECT_SOURCE_DIR}/examples)
endif()
set_tests_properties(${BRDF_WEB_TESTS} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600)
