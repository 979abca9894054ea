monoscan_add_module(mapping
  SOURCES
  PUBLIC_DEPS monoscan::core)
