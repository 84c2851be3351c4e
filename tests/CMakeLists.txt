add_executable(core_tests core_test.cpp)
target_link_libraries(core_tests PRIVATE rescue_core GTest::gtest_main)
gtest_discover_tests(core_tests)
