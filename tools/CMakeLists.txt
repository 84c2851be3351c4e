add_executable(rescue
  main.cpp
  run_command.cpp
  graph_command.cpp
  pe_command.cpp
  scenario_command.cpp
  campaign_command.cpp
  check_command.cpp
)
target_compile_definitions(rescue PRIVATE RESCUE_PYTHON="/usr/bin/python3"
                                          RESCUE_PLOT_SCRIPT="${CMAKE_SOURCE_DIR}/tools/plot")
target_link_libraries(rescue PRIVATE rescue_campaign CLI11::CLI11 spdlog::spdlog)
