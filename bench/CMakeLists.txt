# Benchmarks: speed is measured here, never in tests. Each area registers its own.
add_executable(sim_bench sim_bench.cpp)
target_link_libraries(sim_bench PRIVATE rescue_run benchmark::benchmark)
target_compile_definitions(sim_bench PRIVATE RESCUE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

add_subdirectory(graph)
