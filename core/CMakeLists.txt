add_library(rescue_core
  graph_types.cpp
  signal.cpp
  plant.cpp
  expm.cpp
  cascade.cpp
  propagator.cpp
  piecewise_propagator.cpp
  cascade_propagator.cpp
  cascade_operator.cpp
  parallel.cpp
  row_runs.cpp
  row_runs_avx2.cpp
  crossings.cpp
  output_file.cpp
  zero_dynamics.cpp
  convergence_bounds.cpp
  initial_set.cpp
  linalg.cpp
  linalg_svd.cpp
)
# The zero-dynamics pencil (ZDA construction at load, the stealth check) is cold code
# made of Eigen's SVDs and QZ: -O1 compiles it in a fraction of the time of -O3, with the
# same results (no fast-math, no FMA contraction).
set_source_files_properties(zero_dynamics.cpp PROPERTIES COMPILE_OPTIONS $<$<CONFIG:Release>:-O1>)
# The row kernel's AVX2 build (chosen at run time, where the CPU has AVX2).
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64|i.86")
  set_source_files_properties(row_runs_avx2.cpp PROPERTIES COMPILE_OPTIONS -mavx2)
endif()
# Includes are spelled from the project root (#include "core/expm.hpp"); every library
# and executable gets that path from here, through its link to rescue_core.
target_include_directories(rescue_core PUBLIC ${PROJECT_SOURCE_DIR})
find_package(OpenMP REQUIRED)
target_link_libraries(rescue_core PUBLIC Eigen3::Eigen Boost::headers OpenMP::OpenMP_CXX)
# Eigen must not parallelise its own products: our block loops are the parallelism,
# and a product whose blocking depended on the thread count could change bits.
target_compile_definitions(rescue_core PUBLIC EIGEN_DONT_PARALLELIZE)
