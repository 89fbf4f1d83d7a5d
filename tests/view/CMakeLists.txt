# The live viewer end to end: `fovea run --view` and `fovea view` over HTTP and WebSocket, and the
# page in headless Chromium (skipped where Chromium is absent).
find_package(Boost 1.74 REQUIRED)
fovea_add_test(view_tests SOURCES ViewTest.cpp LIBS fovea::testing Boost::headers nlohmann_json::nlohmann_json)
add_dependencies(view_tests fovea)
target_compile_definitions(view_tests PRIVATE FOVEA_EXECUTABLE="$<TARGET_FILE:fovea>")
