monoscan_add_module(localization
  SOURCES
  PUBLIC_DEPS monoscan::mapping)
