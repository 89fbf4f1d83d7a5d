# One Google Benchmark program for every benchmark: build/bin/fovea-bench.
find_package(benchmark REQUIRED)
file(GLOB FOVEA_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(fovea-bench ${FOVEA_BENCH_SOURCES})
target_link_libraries(fovea-bench PRIVATE fovea::fovea fovea_sim benchmark::benchmark benchmark::benchmark_main)
target_compile_options(fovea-bench PRIVATE ${FOVEA_WARNINGS})
