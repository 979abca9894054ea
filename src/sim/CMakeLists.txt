monoscan_add_module(sim
  SOURCES
  PUBLIC_DEPS monoscan::core monoscan::camera TBB::tbb)
