add_library(rescue_graph
  graph.cpp
  spectral.cpp
  connectivity.cpp
  robustness.cpp
  robustness_search.cpp
  generators.cpp
  generator_catalogue.cpp
  io.cpp
  io_json.cpp
  io_npy.cpp
  io_rules.cpp
  io_graphml.cpp
  io_dot.cpp
  io_boost_writers.cpp
  metrics.cpp
  pe.cpp
)
target_link_libraries(rescue_graph PUBLIC rescue_core rescue_dep_boost_graph Eigen3::Eigen)
# The GraphML reader's XML parser: expat (conforming, streaming).
find_package(EXPAT 2.4 REQUIRED)
target_link_libraries(rescue_graph PRIVATE EXPAT::EXPAT)
# Only the .json graph reader/writer uses JSON.
target_link_libraries(rescue_graph PRIVATE nlohmann_json::nlohmann_json)
