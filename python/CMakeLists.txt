# The brdfc Python module (pybind11), linked with the static libbrdfc so
# that it is one self-contained file.
pybind11_add_module(brdfc_python BrdfcModule.cpp)
set_target_properties(brdfc_python PROPERTIES OUTPUT_NAME brdfc
                      LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
target_link_libraries(brdfc_python PRIVATE brdfc)
target_compile_definitions(brdfc_python PRIVATE BRDFC_VERSION="${PROJECT_VERSION}")
