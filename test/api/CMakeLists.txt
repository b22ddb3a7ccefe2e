# The public API, tested as a user links it: libbrdfc alone.
add_executable(brdfc-api-tests ApiTests.cpp ThreadSafetyTests.cpp ../unit/main.cpp)
target_link_libraries(brdfc-api-tests PRIVATE brdfc_shared Catch2::Catch2 Threads::Threads)
target_compile_definitions(brdfc-api-tests PRIVATE BRDF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
catch_discover_tests(brdfc-api-tests TEST_PREFIX "api: ")

# docs/api.md's example, compiled and run: its output must be the one the
# page shows.
set(API_EXAMPLE ${CMAKE_CURRENT_BINARY_DIR}/api-example.cpp)
add_custom_command(OUTPUT ${API_EXAMPLE}
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/test/support/doc-example.py
          extract ${PROJECT_SOURCE_DIR}/docs/api.md cpp 0 ${API_EXAMPLE}
  DEPENDS ${PROJECT_SOURCE_DIR}/docs/api.md ${PROJECT_SOURCE_DIR}/test/support/doc-example.py
  COMMENT "Extracting the example of docs/api.md")
add_executable(brdfc-api-doc-example ${API_EXAMPLE})
target_link_libraries(brdfc-api-doc-example PRIVATE brdfc_shared)
add_test(NAME api-doc-example
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/test/support/doc-example.py
          run ${PROJECT_SOURCE_DIR}/docs/api.md text 0 $<TARGET_FILE:brdfc-api-doc-example>)
set_tests_properties(api-doc-example PROPERTIES WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

# The public headers alone: include/brdfc/ copied where include/brdf/ is
# not, and a program that includes every one of them compiled against that
# copy only (what an installed package gives a user; the package test
# checks the install itself).
set(PUBLIC_HEADERS_DIR ${CMAKE_CURRENT_BINARY_DIR}/public-headers-only)
add_test(NAME api-public-headers-alone
  COMMAND sh -c "rm -rf \"$1\" && mkdir -p \"$1\" && cp -r \"$2/include/brdfc\" \"$1/\" && rm -rf \"$1/brdfc/runtime\" && \"$3\" -std=c++20 -Wall -Wextra -Werror -fsyntax-only -I\"$1\" \"$2/test/api/public-headers.cpp\" 2>&1 || { echo 'a public header needs something outside include/brdfc/'; exit 1; }"
          sh ${PUBLIC_HEADERS_DIR} ${PROJECT_SOURCE_DIR} ${CMAKE_CXX_COMPILER})
