# An independent Boost.Odeint reference for proximity-switching scenarios (used by tests
# that compare the simulator against it) and its self-tests against analytic solutions.
add_library(proximity_reference STATIC odeint_reference.cpp)
target_include_directories(proximity_reference PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(proximity_reference PUBLIC nlohmann_json::nlohmann_json Boost::headers)

rescue_test(proximity_reference_tests odeint_reference_test.cpp)
target_link_libraries(proximity_reference_tests PRIVATE proximity_reference)

# The simulator's proximity events against the reference.
rescue_test(proximity_tests proximity_test.cpp planar_proximity_test.cpp pair_crossings_test.cpp
            looks_test.cpp)
target_include_directories(proximity_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(proximity_tests PRIVATE proximity_reference rescue_run)
