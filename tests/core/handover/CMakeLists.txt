skylink_add_test(handover_test
  a3_equals_ideal_test.cpp
  a3_tables_test.cpp
  fading_process_test.cpp
  handover_procedure_test.cpp
  l3_filter_test.cpp
  neighbour_table_test.cpp)
