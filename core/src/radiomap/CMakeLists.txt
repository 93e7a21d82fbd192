target_sources(skylink_core PRIVATE grid.cpp)
