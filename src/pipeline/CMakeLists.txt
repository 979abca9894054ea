monoscan_add_module(pipeline
  SOURCES
  PUBLIC_DEPS monoscan::scan monoscan::classify monoscan::camera monoscan::mapping monoscan::localization monoscan::planning monoscan::sim)
