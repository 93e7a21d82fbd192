target_sources(skylink_core PRIVATE field_error.cpp csv.cpp vector_math.cpp)
