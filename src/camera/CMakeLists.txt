monoscan_add_module(camera
  SOURCES
    brightness.cpp
    calibration.cpp
    floor_from_depth.cpp
    floor_frame.cpp
    floor_projection.cpp
    ipm.cpp
    mount.cpp
    noise.cpp
    omni.cpp
    range_model.cpp
    undistort.cpp
  PUBLIC_DEPS monoscan::core ${OpenCV_LIBS})
