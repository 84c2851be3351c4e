set(git_version_cpp ${CMAKE_CURRENT_BINARY_DIR}/git_version.cpp)
add_custom_target(rescue_git_version
  COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_SOURCE_DIR} -DOUT=${git_version_cpp} -P ${CMAKE_SOURCE_DIR}/cmake/git_version.cmake
  BYPRODUCTS ${git_version_cpp}
  COMMENT "Recording the git commit for run provenance")

add_library(rescue_experiments
  json_reader.cpp
  scenario.cpp
  scenario_network.cpp
  scenario_attacks.cpp
  atomic_file.cpp
  trace.cpp
  run.cpp
  graph_json.cpp
  switching.cpp
  attacked_system.cpp
  zda.cpp
  scale_scenario.cpp
  json_path.cpp
  placement.cpp
  campaign.cpp
  campaign_resolve.cpp
  campaign_record.cpp
  campaign_checks.cpp
  campaign_stats.cpp
  campaign_report.cpp
  sqlite_db.cpp
  results_store.cpp
  run_pool.cpp
  progress.cpp
  campaign_cluster.cpp
  campaign_runner.cpp
  checks.cpp
  checks_graph.cpp
  checks_run.cpp
  checks_dynamics.cpp
  checks_oracle.cpp
  checks_stealth.cpp
  ${git_version_cpp}
)
add_dependencies(rescue_experiments rescue_git_version)
target_compile_definitions(rescue_experiments PRIVATE RESCUE_VERSION="${PROJECT_VERSION}")
target_link_libraries(rescue_experiments PUBLIC rescue_detectors rescue_graph nlohmann_json::nlohmann_json
                                                spdlog::spdlog OpenSSL::Crypto SQLite::SQLite3
                                                Threads::Threads)
# MPI campaigns: only the cluster transport needs MPI; everything compiles without it.
# The transport is a module loaded at run time (experiments/campaign_cluster.hpp), so
# that only MPI jobs load Open MPI.
if(RESCUE_HAVE_MPI)
  add_library(rescue_mpi MODULE campaign_cluster_mpi.cpp)
  target_include_directories(rescue_mpi PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(rescue_mpi PRIVATE MPI::MPI_CXX)
  add_dependencies(rescue_experiments rescue_mpi)
  target_compile_definitions(rescue_experiments PRIVATE RESCUE_HAVE_MPI
                             RESCUE_MPI_MODULE="$<TARGET_FILE:rescue_mpi>")
  target_link_libraries(rescue_experiments PRIVATE ${CMAKE_DL_LIBS})
endif()
