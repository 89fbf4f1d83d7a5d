# An obstacle source built outside fovea's source tree, against an installed fovea:
#   cmake -S tests/sdk -B sdk-build -DCMAKE_PREFIX_PATH=<fovea install prefix> && cmake --build sdk-build
# then load it with FOVEA_PLUGIN_PATH=sdk-build (or `pluginPath:` in a pipeline file).
cmake_minimum_required(VERSION 3.25)
project(fovea_sdk_example LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(fovea REQUIRED)
fovea_add_module(KeepOutZoneSource SOURCES KeepOutZoneSource.cpp AREA modeling)

# Its tests, on the installed harness (fovea::testing) and GoogleTest, with the installed plugins
# (<prefix>/<libdir>/fovea/plugins, beside this package's cmake directory) and the one built here.
find_package(GTest REQUIRED)
add_executable(keep_out_zone_tests KeepOutZoneSourceTest.cpp)
target_link_libraries(keep_out_zone_tests PRIVATE fovea::testing fovea::representations GTest::gtest GTest::gtest_main)
get_filename_component(installed_plugins ${fovea_DIR}/../../fovea/plugins ABSOLUTE)
target_compile_definitions(keep_out_zone_tests PRIVATE FOVEA_INSTALLED_PLUGINS="${installed_plugins}"
                           EXAMPLE_PLUGINS="${CMAKE_CURRENT_BINARY_DIR}" KEEP_OUT_CONFIG="${CMAKE_CURRENT_SOURCE_DIR}/keep-out.yaml")
