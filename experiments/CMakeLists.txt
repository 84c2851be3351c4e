add_library(rescue_experiments
  placeholder.cpp
)
target_link_libraries(rescue_experiments PUBLIC rescue_detectors rescue_graph nlohmann_json::nlohmann_json spdlog::spdlog)
