# graph benchmarks (issue 3)
add_executable(graph_bench graph_bench.cpp)
target_link_libraries(graph_bench PRIVATE rescue_graph benchmark::benchmark)
target_compile_definitions(graph_bench PRIVATE RESCUE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
