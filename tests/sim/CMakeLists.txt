monoscan_add_tests(sim
  SOURCES world_test.cpp scene_test.cpp texture_test.cpp lighting_test.cpp renderer_test.cpp
          sensors_test.cpp motion_blur_test.cpp
          trajectory_test.cpp contact_sheet_test.cpp builtin_worlds_test.cpp rgbd_ir_test.cpp
  LIBS monoscan::io)
