# Scene files: specialise each material and emit it for every target.
find_package(nlohmann_json REQUIRED)
add_library(BRDFScene STATIC Scene.cpp)
target_link_libraries(BRDFScene PUBLIC BRDFDriver BRDFTargets nlohmann_json::nlohmann_json)
target_include_directories(BRDFScene PRIVATE ${PROJECT_SOURCE_DIR}/targets/Common)
