# The Python package `rescue`: the extension rescue._core (src/, pybind11) over the same
# libraries as the command line, and the pure-Python half (rescue/). The build tree's
# python/ directory is an importable copy (PYTHONPATH=build/python, used by the tests);
# `cmake --install build --component python` puts it into Debian's python3.
pybind11_add_module(_core
  src/module.cpp
  src/run_bindings.cpp
  src/analysis_bindings.cpp
  src/campaign_bindings.cpp
  src/participants.cpp
)
target_include_directories(_core PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(_core PRIVATE rescue_campaign rescue_reach)
set(package_dir ${CMAKE_CURRENT_BINARY_DIR}/rescue)
set_target_properties(_core PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${package_dir})
set_target_properties(_core PROPERTIES RESCUE_SHARED_DEPS ON)  # rescue_dependency, top CMakeLists

file(GLOB_RECURSE package_sources CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/rescue
     ${CMAKE_CURRENT_SOURCE_DIR}/rescue/*.py)
set(package_copies "")
foreach(name ${package_sources})
  add_custom_command(OUTPUT ${package_dir}/${name}
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/rescue/${name}
                             ${package_dir}/${name}
                     DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/rescue/${name})
  list(APPEND package_copies ${package_dir}/${name})
endforeach()
# The example scenarios and campaigns with the files they name, as package data
# (rescue.examples): each folder under its own name, so that a campaign's
# "../paper/example1.json" still names its scenario from the package.
set(example_folders paper planar zda campaigns compare docs)
set(example_sources experiments/paper experiments/planar experiments/zda experiments/campaigns
    experiments/compare docs/examples)
foreach(folder source IN ZIP_LISTS example_folders example_sources)
  file(GLOB example_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/${source}/*.json
       ${PROJECT_SOURCE_DIR}/${source}/*.csv)
  set(example_files_${folder} ${example_files})
  foreach(file ${example_files})
    get_filename_component(name ${file} NAME)
    add_custom_command(OUTPUT ${package_dir}/examples/${folder}/${name}
                       COMMAND ${CMAKE_COMMAND} -E copy_if_different ${file} ${package_dir}/examples/${folder}/${name}
                       DEPENDS ${file})
    list(APPEND package_copies ${package_dir}/examples/${folder}/${name})
  endforeach()
endforeach()
add_custom_target(rescue_python_package ALL DEPENDS ${package_copies})
add_dependencies(_core rescue_python_package)

execute_process(COMMAND ${Python_EXECUTABLE} -c "import sysconfig; print(sysconfig.get_path('platlib'))"
                OUTPUT_VARIABLE default_site OUTPUT_STRIP_TRAILING_WHITESPACE)
set(RESCUE_PYTHON_SITE ${default_site} CACHE PATH "Where `cmake --install --component python` puts the package")
install(TARGETS _core LIBRARY DESTINATION ${RESCUE_PYTHON_SITE}/rescue COMPONENT python)
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/rescue/ DESTINATION ${RESCUE_PYTHON_SITE}/rescue
        COMPONENT python FILES_MATCHING PATTERN "*.py" PATTERN "__pycache__" EXCLUDE)
foreach(folder ${example_folders})
  install(FILES ${example_files_${folder}} DESTINATION ${RESCUE_PYTHON_SITE}/rescue/examples/${folder}
          COMPONENT python)
endforeach()

# The Python tests (pytest) against the package in this tree and the `rescue` built beside
# it: one ctest entry per test file, so that ctest -j spreads them over the cores.
if(RESCUE_BUILD_TESTS)
  file(GLOB python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.py)
  set(python_test_env "")
  if(RESCUE_TSAN)  # the interpreter is not instrumented: the TSan runtime is preloaded
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libtsan.so
                    OUTPUT_VARIABLE tsan_runtime OUTPUT_STRIP_TRAILING_WHITESPACE)
    set(python_test_env ";LD_PRELOAD=${tsan_runtime}")
  endif()
  foreach(test_file ${python_tests})
    get_filename_component(name ${test_file} NAME_WE)
    add_test(NAME python.${name}
             COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${test_file}
             WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/tests)
    set_tests_properties(python.${name} PROPERTIES
      ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};RESCUE_CLI=$<TARGET_FILE:rescue>;PYDEVD_DISABLE_FILE_VALIDATION=1${python_test_env}"
      TIMEOUT 900)
  endforeach()
endif()
