# `rescue reach` against plain runs of the set's points, the dense transition matrix and an
# independent trust-region solution; and on the command line.
rescue_test(reach_tests reach_test.cpp reach_cli_test.cpp for_all_test.cpp envelope_test.cpp
            reach_campaign_test.cpp reach_proximity_test.cpp for_all_attacked_test.cpp)
target_include_directories(reach_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(reach_tests PRIVATE rescue_reach)
add_dependencies(reach_tests rescue)
