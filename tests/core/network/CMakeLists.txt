skylink_add_test(network_test hex_layout_test.cpp cells_csv_test.cpp cells_csv_errors_test.cpp
                 build_network_test.cpp)
