# rescue_reach: one run for every initial state of a set (docs/reach.md; the set and the
# closed-form extremes over it are core/initial_set): a box read from JSON (box_file), the run with the
# state-transition columns as shadows and its certified decisions (reach; a proximity
# network's links: proximity_set), its JSON and CSV
# (reach_json), with the paper's bounds for every x(0) from checks/ (paper_for_all).
# May use: checks/, run/ and everything below experiments/.
add_library(rescue_reach
  box_file.cpp
  reach.cpp
  proximity_set.cpp
  reach_json.cpp
  paper_for_all.cpp
)
target_link_libraries(rescue_reach PUBLIC rescue_checks)
