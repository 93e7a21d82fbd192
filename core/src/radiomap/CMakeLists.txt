target_sources(skylink_core PRIVATE grid.cpp radio_map.cpp)
