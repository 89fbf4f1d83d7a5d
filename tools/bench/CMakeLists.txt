# One Google Benchmark program for every benchmark: build/bin/fovea-bench.
find_package(benchmark REQUIRED)
# OctoMap: the peer of the mapping benchmarks (MappingBench.cpp).
find_package(octomap REQUIRED)

# Twenty trivial plugins for the scheduler benchmark, outside the real plugin directory.
set(FOVEA_BENCH_PLUGINS ${CMAKE_BINARY_DIR}/bench-plugins)
set(FOVEA_PLUGIN_OUTPUT_DIR ${FOVEA_BENCH_PLUGINS})
unset(FOVEA_PLUGIN_INSTALL_DIR)
foreach(i RANGE 19)
  fovea_add_module(Trivial${i} SOURCES plugins/Trivial.cpp AREA benchmark)
  target_compile_definitions(Trivial${i} PRIVATE TRIVIAL_NAME=Trivial${i} TRIVIAL_INDEX=${i})
  list(APPEND bench_plugins Trivial${i})
endforeach()

file(GLOB FOVEA_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(fovea-bench ${FOVEA_BENCH_SOURCES})
add_dependencies(fovea-bench ${bench_plugins})
target_link_libraries(fovea-bench PRIVATE fovea::fovea fovea_sim benchmark::benchmark benchmark::benchmark_main)
target_compile_definitions(fovea-bench PRIVATE FOVEA_BENCH_PLUGIN_DIR="${FOVEA_BENCH_PLUGINS}")
target_compile_options(fovea-bench PRIVATE ${FOVEA_WARNINGS})
target_include_directories(fovea-bench SYSTEM PRIVATE ${OCTOMAP_INCLUDE_DIRS})
target_link_libraries(fovea-bench PRIVATE ${OCTOMAP_LIBRARIES})
add_dependencies(fovea-bench VisionObstacleMapper StaticObstacleMapper TeammateObstacleMapper SharedObstacleMapper
                 ObstacleMapFusion PathPlanner)
