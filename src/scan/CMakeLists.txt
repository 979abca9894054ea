monoscan_add_module(scan
  SOURCES
  PUBLIC_DEPS monoscan::segment monoscan::camera)
