monoscan_add_module(cluster
  SOURCES feature_map.cpp network_input.cpp cell_stats_encoder.cpp cluster_builder.cpp
          cluster_search.cpp cluster_builders.cpp cluster_metrics.cpp movement.cpp
          terrain_lookup.cpp region_evidence.cpp feature_scaling.cpp
  PUBLIC_DEPS monoscan::core ${OpenCV_LIBS})
