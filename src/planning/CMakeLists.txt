monoscan_add_module(planning
  SOURCES
  PUBLIC_DEPS monoscan::mapping)
