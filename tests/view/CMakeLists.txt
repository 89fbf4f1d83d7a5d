# The live viewer end to end: `fovea run --view` and `fovea view` over HTTP and WebSocket, and the
# page in headless Chromium (skipped where Chromium is absent).
find_package(Boost 1.74 REQUIRED)
find_package(Threads REQUIRED)
fovea_add_test(view_tests SOURCES ViewTest.cpp LIBS fovea::testing Boost::headers nlohmann_json::nlohmann_json)
add_dependencies(view_tests fovea)
target_compile_definitions(view_tests PRIVATE FOVEA_EXECUTABLE="$<TARGET_FILE:fovea>")
fovea_add_test(view_browser_tests SOURCES BrowserTest.cpp LIBS fovea::testing Boost::headers nlohmann_json::nlohmann_json)
add_dependencies(view_browser_tests fovea)
target_compile_definitions(view_browser_tests PRIVATE FOVEA_EXECUTABLE="$<TARGET_FILE:fovea>")
# Not a test: the clients for measuring the viewer's cost by hand (docs/viewer.md).
add_executable(view_clients ViewClients.cpp)
target_link_libraries(view_clients PRIVATE fovea::testing Boost::headers Threads::Threads)
target_compile_options(view_clients PRIVATE ${FOVEA_WARNINGS})
