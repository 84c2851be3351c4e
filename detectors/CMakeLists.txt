add_library(rescue_detectors
  spec.cpp
  local_model.cpp
  observer_models.cpp
  observers.cpp
  dp_msr.cpp
  defence.cpp
)
target_link_libraries(rescue_detectors PUBLIC rescue_events)
