# libFuzzer targets (RESCUE_FUZZ=ON with clang: the `asan` preset builds them beside
# the sanitized tests). Every fuzz/<name>_fuzz.cpp becomes the executable fuzz_<name>,
# linked with the one library whose loader it fuzzes; scripts/fuzz.sh runs them all with
# seeds from fuzz/<name>.seeds and the dictionary fuzz/<name>.dict (fuzz/README.md).
add_custom_target(fuzz_all)
function(rescue_fuzzer name library)
  add_executable(fuzz_${name} ${name}_fuzz.cpp)
  target_link_libraries(fuzz_${name} PRIVATE ${library})
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(fuzz_${name} PRIVATE RESCUE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(fuzz_all fuzz_${name})
  set_property(GLOBAL APPEND PROPERTY rescue_fuzzers ${name})
endfunction()

rescue_fuzzer(scenario rescue_scenario)
rescue_fuzzer(campaign rescue_campaign)
rescue_fuzzer(graph_json rescue_graph)
rescue_fuzzer(graph_graphml rescue_graph)
rescue_fuzzer(graph_dot rescue_graph)
rescue_fuzzer(graph_npy rescue_graph)
rescue_fuzzer(samples rescue_scenario)
rescue_fuzzer(store rescue_campaign)
target_link_libraries(fuzz_store PRIVATE rescue_dep_sqlite)  # damages the store through SQLite

# A new *_fuzz.cpp must be declared above (with its library), or the build says so.
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_fuzz.cpp)
get_property(declared GLOBAL PROPERTY rescue_fuzzers)
foreach(src ${sources})
  get_filename_component(stem ${src} NAME_WE)
  string(REGEX REPLACE "_fuzz$" "" name ${stem})
  if(NOT name IN_LIST declared)
    message(FATAL_ERROR "fuzz/${stem}.cpp is not declared in fuzz/CMakeLists.txt (rescue_fuzzer)")
  endif()
endforeach()
