add_library(rescue_core
  graph_types.cpp
  signal.cpp
  plant.cpp
  expm.cpp
  cascade.cpp
  propagator.cpp
  cascade_propagator.cpp
  roots.cpp
)
target_link_libraries(rescue_core PUBLIC Eigen3::Eigen Boost::headers)
