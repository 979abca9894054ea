monoscan_add_module(pipeline
  SOURCES pixellaser.cpp evaluation.cpp selfsup_online.cpp
  PUBLIC_DEPS monoscan::scan monoscan::selfsup monoscan::classify monoscan::camera monoscan::mapping monoscan::localization monoscan::planning monoscan::sim
  PRIVATE_DEPS TBB::tbb)
