target_sources(skylink_core PRIVATE random.cpp random_direction.cpp speed_profile.cpp
                                    speed_set.cpp trajectory.cpp ziggurat_normal.cpp)
