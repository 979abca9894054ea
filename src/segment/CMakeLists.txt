monoscan_add_module(segment
  SOURCES
  PUBLIC_DEPS monoscan::classify ${OpenCV_LIBS})
