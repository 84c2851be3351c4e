add_library(rescue_events
  spec.cpp
  network.cpp
  simulator.cpp
  schedules.cpp
  proximity.cpp
  pair_crossings.cpp
  crossing_search.cpp
  geofence.cpp
)
target_link_libraries(rescue_events PUBLIC rescue_core OpenSSL::Crypto)
