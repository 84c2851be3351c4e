add_library(rescue_graph
  placeholder.cpp
)
target_link_libraries(rescue_graph PUBLIC rescue_core Boost::graph Eigen3::Eigen)
