monoscan_add_module(slam
  SOURCES config.cpp distance_map.cpp scan_matcher.cpp rbpf.cpp coreslam.cpp
          odometry_source.cpp
  PUBLIC_DEPS monoscan::localization monoscan::mapping
  PRIVATE_DEPS TBB::tbb)
