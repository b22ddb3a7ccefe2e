add_library(BRDFTargetTSL STATIC TslTarget.cpp)
# The shared printer (Common) and the JavaScript both three.js modules share.
target_link_libraries(BRDFTargetTSL PUBLIC BRDFTargetThreeJS)
