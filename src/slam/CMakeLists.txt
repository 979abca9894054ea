monoscan_add_module(slam
  SOURCES config.cpp distance_map.cpp scan_matcher.cpp rbpf.cpp coreslam.cpp
          odometry_source.cpp manhattan_heading.cpp wall_run_metrics.cpp
  PUBLIC_DEPS monoscan::localization monoscan::mapping monoscan::segment
  PRIVATE_DEPS TBB::tbb)
