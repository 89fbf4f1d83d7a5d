# An obstacle source built outside fovea's source tree, against an installed fovea:
#   cmake -S tests/sdk -B sdk-build -DCMAKE_PREFIX_PATH=<fovea install prefix> && cmake --build sdk-build
# then load it with FOVEA_PLUGIN_PATH=sdk-build (or `pluginPath:` in a pipeline file).
cmake_minimum_required(VERSION 3.25)
project(fovea_sdk_example LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(fovea REQUIRED)
fovea_add_module(KeepOutZoneSource SOURCES KeepOutZoneSource.cpp AREA modeling)
