# The simulator's speed goal is checked by a benchmark command whose figures go in
# docs/sim-benchmark.md, never by a test: a rate floor fails on a slower or busier machine. The tests
# here only check the checker, on hand-written samples.
# A sample with one figure below the goal must fail and name it.
cpsdrive_add_expected_failure(steps_per_second_goal_fails_when_unmet LABEL sim
  REGEX "BM_env_batch_step/64/1 +190,000  BELOW GOAL"
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/sim/bench/bench_goal.py
          ${CMAKE_CURRENT_SOURCE_DIR}/data/bench_goal_sample.json)
# The same sample against a lower goal passes (the checker can say yes as well as no).
cpsdrive_add_program_test(steps_per_second_goal_passes_when_met LABEL sim
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/sim/bench/bench_goal.py --goal=150000
          ${CMAKE_CURRENT_SOURCE_DIR}/data/bench_goal_sample.json)
set_tests_properties(sim/steps_per_second_goal_passes_when_met PROPERTIES
  PASS_REGULAR_EXPRESSION "BM_env_batch_step/64/1 +190,000  ok")
