target_sources(skylink_core PRIVATE border_table.cpp grid.cpp radio_map.cpp)
