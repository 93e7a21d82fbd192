skylink_add_test(mobility_test random_test.cpp speed_set_test.cpp speed_profile_test.cpp
                 trajectory_test.cpp random_direction_test.cpp
                 ziggurat_normal_test.cpp)
