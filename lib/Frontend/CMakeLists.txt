# The scanner and parser are generated at build time, never committed.
bison_target(BRDFParser Parser.y ${CMAKE_CURRENT_BINARY_DIR}/Parser.cpp
  DEFINES_FILE ${CMAKE_CURRENT_BINARY_DIR}/Parser.h
  COMPILE_FLAGS "-Wall -Wno-yacc")
flex_target(BRDFLexer Lexer.l ${CMAKE_CURRENT_BINARY_DIR}/Lexer.cpp
  DEFINES_FILE ${CMAKE_CURRENT_BINARY_DIR}/Lexer.h)
add_flex_bison_dependency(BRDFLexer BRDFParser)

add_library(BRDFFrontend STATIC
  Frontend.cpp
  Sema.cpp
  ${BISON_BRDFParser_OUTPUTS}
  ${FLEX_BRDFLexer_OUTPUTS})
target_include_directories(BRDFFrontend PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(BRDFFrontend PUBLIC BRDFIR BRDFAnalysis)
# Flex's generated code trips -Wpedantic and friends; that is its code.
set_source_files_properties(${FLEX_BRDFLexer_OUTPUTS} PROPERTIES COMPILE_OPTIONS "-Wno-sign-compare;-Wno-unused-function;-Wno-pedantic")
