target_sources(skylink_core PRIVATE
  load_scenario.cpp
  number_text.cpp
  range_check.cpp
  scenario_keys.cpp
  scenario_to_yaml.cpp
  section_reader.cpp
  validate_scenario.cpp
  yaml_document.cpp
  yaml_text.cpp)
