add_library(rescue_graph
  graph.cpp
  spectral.cpp
  connectivity.cpp
  robustness.cpp
  robustness_search.cpp
)
target_link_libraries(rescue_graph PUBLIC rescue_core Boost::graph Eigen3::Eigen)
