add_executable(rescue
  main.cpp
  option_values.cpp
  run_command.cpp
  graph_command.cpp
  pe_command.cpp
  scenario_command.cpp
  campaign_command.cpp
  check_command.cpp
  reach_command.cpp
  reference_command.cpp
  unknown_subcommand.cpp
  warnings.cpp
)
target_compile_definitions(rescue PRIVATE RESCUE_PYTHON="/usr/bin/python3"
                                          RESCUE_PLOT_SCRIPT="${CMAKE_SOURCE_DIR}/tools/plot")
target_link_libraries(rescue PRIVATE rescue_campaign rescue_reach CLI11::CLI11 spdlog::spdlog)
# The command line's own code is cold (parsing options, printing): -O1 compiles it in
# half the time of -O3, and every hot path it calls lives in the libraries, built -O3.
# (Optimisation levels do not change results: no fast-math, no FMA contraction.)
target_compile_options(rescue PRIVATE $<$<CONFIG:Release>:-O1>)
# Compiled as two unity files: the commands share their heavy headers (CLI11, JSON,
# the experiments' interfaces), which then are parsed and instantiated twice instead of
# seven times. Safe here: no two command files define a name twice (a clash would be
# a compile error), and none has file-scope using-directives.
set_target_properties(rescue PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 4)
