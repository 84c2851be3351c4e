# Benchmarks: speed is measured here, never in tests. Each area registers its own.
add_subdirectory(graph)
