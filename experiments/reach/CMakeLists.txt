# rescue_reach: one run for every initial state of a set (docs/reach.md): the set and the
# closed-form extremes of an affine norm over it (initial_set), the run with the
# state-transition columns as shadows and its certified decisions (reach), its JSON and CSV
# (reach_json).
# May use: run/ and everything below experiments/.
add_library(rescue_reach
  initial_set.cpp
  box_file.cpp
  reach.cpp
  reach_json.cpp
)
target_link_libraries(rescue_reach PUBLIC rescue_run)
