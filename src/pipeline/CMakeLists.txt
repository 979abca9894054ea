monoscan_add_module(pipeline
  SOURCES pixellaser.cpp evaluation.cpp flood_scanner.cpp
  PUBLIC_DEPS monoscan::scan monoscan::classify monoscan::camera monoscan::mapping monoscan::localization monoscan::planning monoscan::sim
  PRIVATE_DEPS TBB::tbb)
