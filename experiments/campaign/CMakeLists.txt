# rescue_campaign: Monte-Carlo campaigns. The campaign file (campaign, checks as
# metrics), one run's resolved scenario (resolve, placement), running them on threads
# and MPI ranks (runner, run_pool, cluster, progress), the results store (results_store
# on sqlite_db, checked whole before any use by store_check) and the tables and figures'
# data (report, stats, record).
# May use: reach/, checks/, run/, scenario/ and everything below experiments/.
add_library(rescue_campaign
  campaign.cpp
  checks.cpp
  placement.cpp
  resolve.cpp
  record.cpp
  stats.cpp
  report.cpp
  sqlite_db.cpp
  results_store.cpp
  store_check.cpp
  run_pool.cpp
  progress.cpp
  cluster.cpp
  runner.cpp
)
target_link_libraries(rescue_campaign PUBLIC rescue_reach rescue_checks
                      PRIVATE rescue_dep_sqlite Threads::Threads Boost::headers)  # stats: Student t
# MPI campaigns: only the cluster transport needs MPI; everything compiles without it.
# The transport is a module loaded at run time (cluster.hpp), so that only MPI jobs
# load Open MPI.
if(RESCUE_HAVE_MPI)
  add_library(rescue_mpi MODULE cluster_mpi.cpp)
  target_include_directories(rescue_mpi PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(rescue_mpi PRIVATE MPI::MPI_CXX)
  add_dependencies(rescue_campaign rescue_mpi)
  set_property(SOURCE cluster.cpp APPEND PROPERTY COMPILE_DEFINITIONS RESCUE_HAVE_MPI
               RESCUE_MPI_MODULE="$<TARGET_FILE:rescue_mpi>")
  target_link_libraries(rescue_campaign PRIVATE ${CMAKE_DL_LIBS})
endif()
