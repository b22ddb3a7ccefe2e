# brdf-studio's logic without Qt (docs/studio.md): the compile session,
# slider mapping, debouncing, presets. Built with the renderer, so its unit
# tests run wherever brdf-render does, with or without Qt.
add_library(BRDFStudio STATIC Arcball.cpp SliderMapping.cpp StudioSession.cpp)
target_link_libraries(BRDFStudio PUBLIC brdfc BRDFRenderCore BRDFDriver ${BRDF_FMT} nlohmann_json::nlohmann_json)
