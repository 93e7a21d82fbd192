skylink_add_test(channel_test uma_av_test.cpp nakagami_test.cpp)
