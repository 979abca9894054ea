monoscan_add_tests(cluster SOURCES network_input_test.cpp feature_map_test.cpp
                   cell_stats_encoder_test.cpp cluster_builder_test.cpp cluster_metrics_test.cpp
                   movement_test.cpp terrain_lookup_test.cpp
                   region_evidence_test.cpp feature_scaling_test.cpp)
