monoscan_add_module(io
  SOURCES atomic_file.cpp progress.cpp
  PUBLIC_DEPS monoscan::core ${OpenCV_LIBS}
  PRIVATE_DEPS yaml-cpp nlohmann_json::nlohmann_json ZLIB::ZLIB)
