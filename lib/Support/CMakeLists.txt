add_library(BRDFSupport STATIC
  Diagnostic.cpp
  Identifier.cpp
  LargeInputHeap.cpp
  Limits.cpp
  Remark.cpp
  NumberFormat.cpp
  OutputFile.cpp
  ParameterHints.cpp
  SourceBuffer.cpp
  Spelling.cpp
  Utf8.cpp
  WarningPolicy.cpp)
target_include_directories(BRDFSupport PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>)
