# One GoogleTest executable per library; each folder registers its own.
function(rescue_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE RESCUE_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                                             RESCUE_BINARY="$<TARGET_FILE:rescue>")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

rescue_test(core_tests core_test.cpp)
target_link_libraries(core_tests PRIVATE rescue_core)

add_subdirectory(graph)
