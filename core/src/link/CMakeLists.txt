target_sources(skylink_core PRIVATE link_model.cpp ergodic_rate.cpp)
