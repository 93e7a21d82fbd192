target_sources(skylink_core PRIVATE uma_av.cpp nakagami.cpp)
