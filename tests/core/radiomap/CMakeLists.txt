skylink_add_test(radiomap_test grid_spec_test.cpp evaluate_grid_test.cpp summarise_grid_test.cpp
                 radio_map_cache_test.cpp radio_map_sampler_test.cpp radio_map_key_test.cpp LIBS spdlog::spdlog)
