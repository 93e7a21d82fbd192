skylink_add_test(common_test vector_math_test.cpp csv_test.cpp units_test.cpp field_error_test.cpp)
