monoscan_add_module(camera
  SOURCES
  PUBLIC_DEPS monoscan::core ${OpenCV_LIBS})
