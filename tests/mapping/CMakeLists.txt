monoscan_add_tests(mapping
  SOURCES config_test.cpp grid_geometry_test.cpp grid_storage_test.cpp ray_casting_test.cpp
          log_odds_update_test.cpp reflection_map_test.cpp distance_transform_test.cpp
          scan_cut_test.cpp map_agreement_test.cpp)
