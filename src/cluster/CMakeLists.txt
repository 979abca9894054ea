monoscan_add_module(cluster
  SOURCES feature_map.cpp network_input.cpp
  PUBLIC_DEPS monoscan::core ${OpenCV_LIBS})
