# One GoogleTest executable per library; each folder registers its own.
function(rescue_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE GTest::gtest_main rescue_core)  # support.hpp uses core
  target_compile_definitions(${name} PRIVATE RESCUE_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                                             RESCUE_BINARY="$<TARGET_FILE:rescue>")
  # The tests' own code is compiled -O1 (half the time of -O3); the libraries they test
  # keep the build type's flags, so the Release pass tests the -O3 code users run.
  target_compile_options(${name} PRIVATE $<$<CONFIG:Release>:-O1>)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

rescue_test(core_tests core_test.cpp cascade_operator_test.cpp crossings_test.cpp
           convergence_bounds_test.cpp)
target_link_libraries(core_tests PRIVATE rescue_core)

add_subdirectory(graph)
add_subdirectory(layout)
add_subdirectory(docs)
add_subdirectory(reference)
add_subdirectory(defences)
add_subdirectory(schema)
add_subdirectory(proximity)
add_subdirectory(planar)
add_subdirectory(reach)

rescue_test(events_tests events_test.cpp)
target_link_libraries(events_tests PRIVATE rescue_events)

rescue_test(experiments_tests experiments_test.cpp crossing_time_test.cpp scenario_limits_test.cpp)
target_link_libraries(experiments_tests PRIVATE rescue_run)

rescue_test(campaign_tests campaign_test.cpp)
target_link_libraries(campaign_tests PRIVATE rescue_campaign)

rescue_test(campaign_e2e_tests campaign_e2e_test.cpp)
target_link_libraries(campaign_e2e_tests PRIVATE Eigen3::Eigen nlohmann_json::nlohmann_json)
add_dependencies(campaign_e2e_tests rescue)
if(RESCUE_HAVE_MPI AND RESCUE_MPIEXEC)
  target_compile_definitions(campaign_e2e_tests PRIVATE RESCUE_MPIEXEC="${RESCUE_MPIEXEC}")
else()
  target_compile_definitions(campaign_e2e_tests PRIVATE RESCUE_MPIEXEC="")
endif()

# Paired campaigns (common_random_numbers) through the CLI.
rescue_test(campaign_paired_tests campaign_paired_test.cpp)
target_link_libraries(campaign_paired_tests PRIVATE nlohmann_json::nlohmann_json)
add_dependencies(campaign_paired_tests rescue)

# Damaged results stores, written by the CLI and damaged through SQLite's C API.
rescue_test(campaign_store_tests campaign_store_test.cpp)
target_link_libraries(campaign_store_tests PRIVATE rescue_dep_sqlite nlohmann_json::nlohmann_json)
add_dependencies(campaign_store_tests rescue)

rescue_test(e2e_tests e2e_test.cpp output_paths_test.cpp)
target_link_libraries(e2e_tests PRIVATE Eigen3::Eigen nlohmann_json::nlohmann_json)
add_dependencies(e2e_tests rescue)

rescue_test(cli_numbers_tests cli_numbers_test.cpp)
target_link_libraries(cli_numbers_tests PRIVATE nlohmann_json::nlohmann_json)
add_dependencies(cli_numbers_tests rescue)

rescue_test(bad_inputs_tests bad_inputs_test.cpp)
target_link_libraries(bad_inputs_tests PRIVATE Eigen3::Eigen nlohmann_json::nlohmann_json)
add_dependencies(bad_inputs_tests rescue)

rescue_test(determinism_tests determinism_test.cpp readouts_test.cpp)
target_link_libraries(determinism_tests PRIVATE rescue_run)
add_dependencies(determinism_tests rescue)

# Runs side by side in one process; the ThreadSanitizer pass (scripts/tsan.sh) runs it.
rescue_test(concurrency_tests concurrency_test.cpp)
target_link_libraries(concurrency_tests PRIVATE rescue_run)

rescue_test(guards_tests guards_test.cpp)
target_link_libraries(guards_tests PRIVATE Eigen3::Eigen nlohmann_json::nlohmann_json)
add_dependencies(guards_tests rescue)

rescue_test(detectors_tests detectors_test.cpp)
target_link_libraries(detectors_tests PRIVATE rescue_detectors)

rescue_test(paper_tests paper_test.cpp)
target_link_libraries(paper_tests PRIVATE rescue_run)

rescue_test(scale_tests scale_test.cpp)
target_link_libraries(scale_tests PRIVATE rescue_run)

rescue_test(zda_tests zda_test.cpp)
target_link_libraries(zda_tests PRIVATE rescue_checks)

rescue_test(checks_tests checks_test.cpp checks_evaluators_test.cpp theorem_threshold_test.cpp)
target_link_libraries(checks_tests PRIVATE rescue_checks)
add_dependencies(checks_tests rescue)

rescue_test(campaign_checks_tests campaign_checks_test.cpp campaign_checks_e2e_test.cpp)
target_link_libraries(campaign_checks_tests PRIVATE rescue_campaign)
add_dependencies(campaign_checks_tests rescue)
if(RESCUE_HAVE_MPI AND RESCUE_MPIEXEC)
  target_compile_definitions(campaign_checks_tests PRIVATE RESCUE_MPIEXEC="${RESCUE_MPIEXEC}")
else()
  target_compile_definitions(campaign_checks_tests PRIVATE RESCUE_MPIEXEC="")
endif()

# Warnings about suspicious input (tests/suspicious_inputs/), the CLI and the loaders.
rescue_test(warnings_tests warnings_test.cpp)
target_link_libraries(warnings_tests PRIVATE rescue_campaign)
add_dependencies(warnings_tests rescue)

# "did you mean": misspelt subcommands and JSON keys.
rescue_test(suggestions_tests suggestions_test.cpp)
target_link_libraries(suggestions_tests PRIVATE rescue_scenario)
add_dependencies(suggestions_tests rescue)

# Seeds written as JSON strings, read in either form.
rescue_test(seeds_tests seeds_test.cpp)
target_link_libraries(seeds_tests PRIVATE rescue_scenario)
add_dependencies(seeds_tests rescue)
