add_library(rescue_detectors
  placeholder.cpp
)
target_link_libraries(rescue_detectors PUBLIC rescue_events rescue_graph)
