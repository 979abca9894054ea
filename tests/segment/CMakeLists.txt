monoscan_add_tests(segment LIBS monoscan::io SOURCES mask_boundary_test.cpp column_search_test.cpp flood_fill_floor_test.cpp wall_segments_test.cpp dbg_test.cpp WITHOUT_AVX2_TOO)
