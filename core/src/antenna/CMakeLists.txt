target_sources(skylink_core PRIVATE element_pattern.cpp array_factor.cpp)
