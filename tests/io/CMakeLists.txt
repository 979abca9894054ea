monoscan_add_tests(io SOURCES atomic_file_test.cpp progress_test.cpp)
