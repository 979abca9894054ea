monoscan_add_module(segment
  SOURCES mask_boundary.cpp column_search.cpp
  PUBLIC_DEPS monoscan::classify ${OpenCV_LIBS})
