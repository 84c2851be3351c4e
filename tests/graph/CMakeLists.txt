rescue_test(graph_tests
  metrics_test.cpp
  robustness_test.cpp
  milp_test.cpp
  generators_test.cpp
  generators_property_test.cpp
  io_test.cpp
  pe_test.cpp
  cli_test.cpp
)
target_link_libraries(graph_tests PRIVATE rescue_graph nlohmann_json::nlohmann_json)
add_dependencies(graph_tests rescue)  # the CLI tests run it
