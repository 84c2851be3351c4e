# rescue_run: one run of a Scenario. The resolution stage (resolution: what every run of a
# scenario needs, computed once) and the single assembly of a scenario into a ready
# simulator with its participants (assembly), the run and its summary (run), its
# outputs (trace, samples, residuals), the applied
# switching signal (switching), its PE analysis (pe_report) and the JSON users read of graph
# metrics (graph_json).
# May use: scenario/ and everything below experiments/.
set(git_version_cpp ${CMAKE_CURRENT_BINARY_DIR}/git_version.cpp)
add_custom_target(rescue_git_version
  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DOUT=${git_version_cpp}
          -DVERSION=${PROJECT_VERSION} -P ${PROJECT_SOURCE_DIR}/cmake/git_version.cmake
  BYPRODUCTS ${git_version_cpp}
  COMMENT "Recording the version and git commit for run provenance")
add_library(rescue_run
  assembly.cpp
  run.cpp
  trace.cpp
  switching.cpp
  theorem_threshold.cpp
  envelope_threshold.cpp
  resolution.cpp
  summary.cpp
  graph_json.cpp
  pe_report.cpp
  ${git_version_cpp}
)
add_dependencies(rescue_run rescue_git_version)
target_link_libraries(rescue_run PUBLIC rescue_scenario)
