# experiments/: from files to results, in five rooms, each its own library so that the
# build enforces the direction (a room may use the rooms above it in this list and the
# libraries below experiments/, never the rooms after it):
#   scenario/  reading and validating scenario JSON into a Scenario (and ZDA construction)
#   run/       one assembly of a Scenario into a simulator, one run, its outputs
#   checks/    the paper's theorem checks on a scenario
#   reach/     one run for every initial state of a set (exact envelopes, certified tests)
#   campaign/  Monte-Carlo campaigns: files, resolution, runners, the results store, reports
add_subdirectory(scenario)
add_subdirectory(run)
add_subdirectory(checks)
add_subdirectory(reach)
add_subdirectory(campaign)
