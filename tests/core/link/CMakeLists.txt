skylink_add_test(link_test link_test_support.cpp link_model_test.cpp link_metrics_test.cpp ergodic_rate_test.cpp
                 ergodic_rate_monte_carlo_test.cpp mean_powers_test.cpp)
