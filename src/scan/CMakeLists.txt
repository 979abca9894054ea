monoscan_add_module(scan
  SOURCES boundary_to_scan.cpp
  PUBLIC_DEPS monoscan::segment monoscan::camera)
