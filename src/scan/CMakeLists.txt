monoscan_add_module(scan
  SOURCES angular_smoothing.cpp boundary_to_scan.cpp gp_range.cpp gp_range_model.cpp
  PUBLIC_DEPS monoscan::segment monoscan::camera)
