add_library(BRDFSupport STATIC
  Diagnostic.cpp
  Remark.cpp
  NumberFormat.cpp
  OutputFile.cpp
  SourceBuffer.cpp
  Spelling.cpp
  Utf8.cpp)
target_include_directories(BRDFSupport PUBLIC ${CMAKE_SOURCE_DIR}/include)
