monoscan_add_module(camera
  SOURCES floor_projection.cpp
  PUBLIC_DEPS monoscan::core ${OpenCV_LIBS})
