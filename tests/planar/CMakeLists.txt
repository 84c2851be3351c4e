# Agents in the plane and in space (agents.dimension 2, 3) against independent truths:
# the dense Kronecker system, rotations, the one-dimensional scalar form.
rescue_test(planar_tests kronecker_test.cpp invariance_test.cpp)
target_include_directories(planar_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(planar_tests PRIVATE rescue_run)
