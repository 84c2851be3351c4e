add_library(rescue_detectors
  spec.cpp
  defence.cpp
)
target_link_libraries(rescue_detectors PUBLIC rescue_events rescue_graph)
