monoscan_add_module(drive
  SOURCES config.cpp true_map.cpp camera_scans.cpp drive_loop.cpp travel_time.cpp
  PUBLIC_DEPS monoscan::pipeline monoscan::planning monoscan::mapping monoscan::sim)
