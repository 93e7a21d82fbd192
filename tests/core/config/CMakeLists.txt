skylink_add_test(config_test
  load_scenario_test.cpp
  load_errors_test.cpp
  load_valid_scenario_test.cpp
  paper_yaml_test.cpp
  robustness_test.cpp
  scenario_to_yaml_test.cpp
  validate_scenario_test.cpp
  LIBS yaml-cpp)
