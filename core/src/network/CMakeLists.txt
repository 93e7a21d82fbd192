target_sources(skylink_core PRIVATE hex_layout.cpp cells_csv.cpp)
