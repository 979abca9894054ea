monoscan_add_tests(pipeline SOURCES pixellaser_test.cpp illumination_test.cpp evaluation_test.cpp selfsup_online_test.cpp flood_scanner_test.cpp soak_test.cpp birdseye_grid_test.cpp selfsup_scanner_test.cpp scan_confidence_test.cpp scan_confidence_sim_test.cpp study_pool_test.cpp SHARDS 2
  LIBS monoscan::sim monoscan::drive monoscan::io)  # the simulated lab for scan_confidence_sim_test
