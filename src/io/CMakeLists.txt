# io reads and writes every module's types; its sources are globbed so that each format can be
# added as its own file pair without touching this list.
file(GLOB MONOSCAN_IO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
monoscan_add_module(io
  SOURCES ${MONOSCAN_IO_SOURCES}
  PUBLIC_DEPS monoscan::pipeline monoscan::mapping monoscan::sim monoscan::cluster
              nlohmann_json::nlohmann_json
              ${OpenCV_LIBS}
  PRIVATE_DEPS yaml-cpp ZLIB::ZLIB)
