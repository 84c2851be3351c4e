cmake_minimum_required(VERSION 3.22)
project(rescue_sim VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(RESCUE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(RESCUE_BUILD_TESTS "Build the GoogleTest suites" ON)
option(RESCUE_BUILD_BENCH "Build the Google Benchmark targets" ON)
option(RESCUE_WITH_MPI "Build MPI campaign support when MPI is found" ON)
option(RESCUE_FUZZ "Build libFuzzer targets (needs clang)" OFF)
option(RESCUE_TSAN "Build with ThreadSanitizer (the concurrency tests' pass, scripts/tsan.sh)" OFF)
# ON: the Python package rescue (python/, pybind11) when pybind11 is found; REQUIRED: stop
# when it is not (scripts/test.sh, so the Python tests cannot silently go missing); OFF.
set(RESCUE_PYTHON ON CACHE STRING "Build the Python package: ON (when found), REQUIRED or OFF")

add_compile_options(-Wall -Wextra)
# The sanitizer pass (preset asan: clang, -O1 -gline-tables-only) builds the tests and,
# with RESCUE_FUZZ, the libFuzzer targets in one tree: everything is checked by
# ASan/UBSan and instrumented for libFuzzer's coverage; only the fuzz/ executables link
# libFuzzer's main (-fsanitize=fuzzer).
if(RESCUE_SANITIZE OR RESCUE_FUZZ)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
# The ThreadSanitizer pass (preset tsan, scripts/tsan.sh: g++, whose shared TSan runtime
# can be preloaded into the uninstrumented Python interpreter) builds the concurrency
# tests, the campaign pool's tests and the Python package: every memory access of runs
# side by side is checked. Their systems stay below the row threshold, so no OpenMP
# region (libgomp is not instrumented) is entered.
if(RESCUE_TSAN)
  if(RESCUE_SANITIZE OR RESCUE_FUZZ)
    message(FATAL_ERROR "RESCUE_TSAN cannot be combined with ASan (RESCUE_SANITIZE, RESCUE_FUZZ)")
  endif()
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()
if(RESCUE_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "RESCUE_FUZZ needs clang and libFuzzer: cmake --preset asan")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# Link Boost.Graph (with the part of Boost.Regex it uses, and so no ICU), OpenSSL's
# libcrypto and SQLite statically: a `rescue run` of a small scenario is over in a few
# milliseconds, and loading those shared libraries alone took about 15 ms of it.
option(RESCUE_STATIC_DEPS "Link Boost.Graph, libcrypto and SQLite statically" ON)
if(RESCUE_STATIC_DEPS)
  set(Boost_USE_STATIC_LIBS ON)
  set(OPENSSL_USE_STATIC_LIBS TRUE)
endif()
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED COMPONENTS graph)
find_package(spdlog REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(OpenSSL REQUIRED)
find_package(Threads REQUIRED)
find_package(SQLite3 REQUIRED)
if(RESCUE_STATIC_DEPS)
  find_library(RESCUE_SQLITE3_STATIC NAMES libsqlite3.a)
  if(RESCUE_SQLITE3_STATIC)
    set_target_properties(SQLite::SQLite3 PROPERTIES IMPORTED_LOCATION ${RESCUE_SQLITE3_STATIC}
                                                     INTERFACE_LINK_LIBRARIES "Threads::Threads;dl;m")
  endif()
endif()
set(RESCUE_HAVE_MPI OFF)
if(RESCUE_WITH_MPI)
  set(MPI_CXX_SKIP_MPICXX ON)  # the C API only
  find_package(MPI COMPONENTS CXX)
  if(MPI_CXX_FOUND)
    set(RESCUE_HAVE_MPI ON)
    find_program(RESCUE_MPIEXEC NAMES mpirun mpiexec HINTS ${MPIEXEC_EXECUTABLE})
  else()
    message(STATUS "MPI not found: campaigns run on threads only (RESCUE_WITH_MPI ignored)")
  endif()
endif()

# The Python package links the same static libraries into a shared module, so they are
# compiled position-independent (the default build is PIE already: no change of code
# paths or results). Not in the ASan tree: the interpreter is not instrumented. In the
# TSan tree it is built, and run with the TSan runtime preloaded (scripts/tsan.sh).
set(RESCUE_HAVE_PYTHON OFF)
if(RESCUE_PYTHON AND NOT RESCUE_SANITIZE AND NOT RESCUE_FUZZ)
  if(NOT Python_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3)  # Debian's, with its numpy and pandas
  endif()
  set(PYBIND11_FINDPYTHON ON)
  find_package(Python COMPONENTS Interpreter Development.Module)
  find_package(pybind11 CONFIG QUIET)
  if(pybind11_FOUND AND Python_FOUND)
    set(RESCUE_HAVE_PYTHON ON)
    set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  else()
    if(RESCUE_PYTHON STREQUAL "REQUIRED")
      message(FATAL_ERROR "RESCUE_PYTHON=REQUIRED, but pybind11 or the Python headers are missing: "
                          "RESCUE_WITH_PYTHON=1 bash scripts/install-deps.sh")
    endif()
    message(STATUS "pybind11 or Python headers not found: no Python package (RESCUE_PYTHON ignored)")
  endif()
endif()

# The dependencies linked statically into the executables (RESCUE_STATIC_DEPS), each as
# an interface target that gives a target with the property RESCUE_SHARED_DEPS (the
# Python module) the shared library instead: Debian's static archives of Boost.Graph and
# SQLite are not position-independent, so they cannot go into a shared object.
function(rescue_dependency name imported shared_name)
  add_library(${name} INTERFACE)
  if(RESCUE_HAVE_PYTHON AND RESCUE_STATIC_DEPS)
    find_library(${name}_shared NAMES ${shared_name} REQUIRED)
    target_include_directories(${name} INTERFACE
                               $<TARGET_PROPERTY:${imported},INTERFACE_INCLUDE_DIRECTORIES>)
    target_link_libraries(${name} INTERFACE
      "$<IF:$<BOOL:$<TARGET_PROPERTY:RESCUE_SHARED_DEPS>>,${${name}_shared},${imported}>")
  else()
    target_link_libraries(${name} INTERFACE ${imported})
  endif()
endfunction()
rescue_dependency(rescue_dep_boost_graph Boost::graph libboost_graph.so.${Boost_VERSION_STRING})
rescue_dependency(rescue_dep_sqlite SQLite::SQLite3 libsqlite3.so.0)

add_subdirectory(core)
add_subdirectory(graph)
add_subdirectory(events)
add_subdirectory(detectors)
add_subdirectory(experiments)
add_subdirectory(tools)

if(RESCUE_FUZZ)
  add_subdirectory(fuzz)
endif()
if(RESCUE_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()
if(RESCUE_HAVE_PYTHON)
  add_subdirectory(python)  # after enable_testing: it adds the Python tests
endif()
if(RESCUE_BUILD_BENCH)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(bench)
  endif()
endif()

# The rooms and the libraries each links, for the layout test (tests/layout): a room's
# sources may include only headers of the rooms it links, directly or through them.
set(rescue_rooms rescue_core rescue_graph rescue_events rescue_detectors rescue_scenario
                 rescue_run rescue_checks rescue_reach rescue_campaign rescue)
if(TARGET _core)
  list(APPEND rescue_rooms _core)
endif()
set(rooms_json "{")
foreach(room ${rescue_rooms})
  get_target_property(dir ${room} SOURCE_DIR)
  get_target_property(links ${room} LINK_LIBRARIES)
  file(RELATIVE_PATH rel ${PROJECT_SOURCE_DIR} ${dir})
  set(list "")
  foreach(l ${links})
    if(TARGET ${l} AND l IN_LIST rescue_rooms)
      string(APPEND list "\"${l}\",")
    endif()
  endforeach()
  string(REGEX REPLACE ",$" "" list "${list}")
  string(APPEND rooms_json "\"${room}\": {\"dir\": \"${rel}\", \"links\": [${list}]},")
endforeach()
string(REGEX REPLACE ",$" "}" rooms_json "${rooms_json}")
file(WRITE ${PROJECT_BINARY_DIR}/rooms.json "${rooms_json}\n")
