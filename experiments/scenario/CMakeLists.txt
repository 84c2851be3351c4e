# rescue_scenario: a scenario file -> an immutable, validated experiments::Scenario.
# Strict JSON reading that names file and path in every error (json_reader; the closest
# allowed key for an unknown one: closest_name), dotted paths into scenario JSON
# (json_path), the loader (scenario, network, attacks) and its warnings about valid but
# suspicious values (warnings), the
# visitors of declared parameters that read, document and write them in JSON
# (parameter_visitors), the defences and the signals through their registries
# (defences_json, signal_kinds), the
# zero-dynamics attack built at load time (zda, attacked_system), and generated scale
# scenarios. May use: core, events (specs), detectors (specs, local models), graph (file
# readers, generators). Nothing here runs a simulation.
add_library(rescue_scenario
  json_reader.cpp
  agents_form.cpp
  initial_set_json.cpp
  closest_name.cpp
  json_path.cpp
  scenario.cpp
  parameter_visitors.cpp
  defences_json.cpp
  signal_kinds.cpp
  network.cpp
  attacks.cpp
  attacked_system.cpp
  zda.cpp
  warnings.cpp
  scale_scenario.cpp
)
target_link_libraries(rescue_scenario
  PUBLIC rescue_events rescue_detectors rescue_graph nlohmann_json::nlohmann_json
  PRIVATE OpenSSL::Crypto)
