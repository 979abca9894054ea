monoscan_add_module(segment
  SOURCES mask_boundary.cpp column_search.cpp edge_snap.cpp column_sums.cpp thin_bars.cpp
    side_edges.cpp floor_references.cpp raw_rays.cpp flood_fill_floor.cpp wall_segments.cpp
  PUBLIC_DEPS monoscan::classify monoscan::camera ${OpenCV_LIBS})
# As in src/features: GCC's -O2 cost model leaves loops of unknown trip count scalar, such as the
# running column sums (add_bytes); the -O3 model vectorises them, with the same integers.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(monoscan_segment PRIVATE -fvect-cost-model=dynamic)
endif()
# SLICO superpixels (superpixel_vote.cpp): OpenCV contrib's ximgproc (Debian libopencv-contrib-dev).
find_package(OpenCV 4 REQUIRED COMPONENTS ximgproc)
target_sources(monoscan_segment PRIVATE superpixel_vote.cpp)
target_link_libraries(monoscan_segment PRIVATE opencv_ximgproc)
